# render: see later issues

# costs: see later issues

# solver: see later issues

# checks: see later issues

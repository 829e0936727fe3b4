# passes/

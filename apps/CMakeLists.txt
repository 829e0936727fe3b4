# apps/

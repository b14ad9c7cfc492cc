"""Repository-level pytest configuration: which source files doctests may import."""

collect_ignore = ["src/gearfault/__main__.py", "Snakefile", "workflow"]

"""Demo parts: each module has ``build(doc, out_dir) -> list of printable lines``."""

# Table of contents (Jupyter Book 1.x, sphinx-external-toc format).
# Only the files listed here are built (only_build_toc_files: true in _config.yml).
# Paths are relative to the repository root, without file extension.
format: jb-book
root: book/intro
# chapters:
#   - file: book/01_geometry
#   - file: book/02_inverse_kinematics

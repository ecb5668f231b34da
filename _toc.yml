# Table of contents (Jupyter Book 1.x, sphinx-external-toc format).
# Only the files listed here are built (only_build_toc_files: true in _config.yml).
# Paths are relative to the repository root, without file extension.
format: jb-book
root: book/intro
parts:
  - caption: The mechanism
    numbered: true
    chapters:
      - file: book/01-robot
      - file: book/02-frames
      - file: book/03-geometry
  - caption: Kinematics
    numbered: true
    chapters:
      - file: book/04-velocities
      - file: book/05-accelerations
      - file: book/06-virtual-velocities
  - caption: Dynamics
    numbered: true
    chapters:
      - file: book/07-wrenches
      - file: book/08-virtual-work
      - file: book/09-simulations
      - file: book/10-validation
      - file: book/11-explorer
  - caption: Beyond the paper
    numbered: true
    chapters:
      - file: book/12-control
  - caption: Appendices
    chapters:
      - file: book/appendix-notation
      - file: book/errata
      - file: book/api
      - file: book/bibliography
  # reader edition only: tools/student_site.py leaves this part out of the student site
  - caption: For instructors
    chapters:
      - file: book/instructors
      - file: book/course-guide

#######################################################################################
# Jupyter Book 1.x configuration for "The 3-PRP Planar Parallel Robot".
# Build with `make book` (which runs `jupyter-book build . -W -n --keep-going`).
# The book's root is the repository root; chapters live in book/ and are listed in
# _toc.yml. Only files listed in _toc.yml are built (only_build_toc_files).
#######################################################################################
title: "The 3-PRP Planar Parallel Robot: Kinematics and Dynamics"
author: "prp3-book authors"
copyright: "2026"
logo: ""

only_build_toc_files: true
exclude_patterns:
  - .venv
  - _build
  - .pytest_cache
  - src
  - tests
  - benchmarks
  - node_modules
  - README.md
  - .ci
  - tools
  - book/_ext
  - "**.ipynb_checkpoints"

#######################################################################################
# Execution: every notebook is executed on every build (no cache), so that a change
# in src/prp3lib can never be hidden by stale outputs. A failing cell is a build
# warning, and -W turns it into a build failure.
execute:
  execute_notebooks: force
  timeout: 300
  allow_errors: false
  run_in_temp: false
  stderr_output: show

#######################################################################################
parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath
    - colon_fence

#######################################################################################
# Bibliography (sphinxcontrib-bibtex ships with jupyter-book). Cite with {cite}`key`.
bibtex_bibfiles:
  - book/references.bib

#######################################################################################
html:
  use_repository_button: true
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  baseurl: ""

# >>> CHANGE ME: the real repository of this book. It is used by the repository
# button and by the Binder / Colab / JupyterHub launch buttons. <<<
repository:
  url: https://github.com/prp3-book/prp3-book
  path_to_book: ""
  branch: main

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: "https://mybinder.org"
  colab_url: "https://colab.research.google.com"
  jupyterhub_url: "https://hub.example.org"  # CHANGE ME: your JupyterHub, or "" to hide
  thebe: false  # thebe would load its JavaScript from a CDN: keep it off (offline book)

#######################################################################################
sphinx:
  extra_extensions:
    - sphinx_exercise
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
    - sphinx.ext.mathjax
  local_extensions:
    prp3_offline: book/_ext  # dedupe scripts, no thebe CDN loader (book/_ext/prp3_offline.py)
  # merge the settings below into jupyter-book's (keeps repository/launch options)
  recursive_update: true
  config:
    html_theme_options:
      use_download_button: true   # download each page as .ipynb / .md source, or print to PDF
      use_source_button: false
    # MathJax 3 is vendored from npm (see Makefile target `vendor`) into _build/vendor,
    # which is served as _static/: pages typeset math without any network access.
    bibtex_reference_style: author_year   # {cite:t} -> "Staicu and Chablat [2012]"
    html_static_path:
      - _build/vendor
    mathjax_path: mathjax/es5/tex-mml-chtml.js
    # Never load the ipywidgets html-manager / require.js from a CDN. Widgets are
    # interactive only in JupyterLab (`make lab`); in the static book they render
    # as nothing, so pair every widget with a static figure.
    nb_ipywidgets_js: {}
    # autodoc + napoleon (numpydoc style docstrings) for prp3lib
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_rtype: false
    napoleon_preprocess_types: false
    autodoc_member_order: bysource
    autodoc_typehints: description
    autodoc_default_options:
      members: true
    # -n (nitpicky) stays strict for cross-references to prp3lib and to pages, but
    # numpydoc type fields ("(N, 3) ndarray", "float, optional", ...) name types
    # that have no target offline (no intersphinx: the build has no network).
    nitpick_ignore_regex:
      - ["py:class", "(?!prp3lib\\.).*"]
      - ["py:(obj|data)", "(typing|collections\\.abc|numpy|np)\\..*"]

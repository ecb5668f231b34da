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
    - substitution   # {{ name }}: myst_substitutions filled by book/_ext/prp3_course.py (PRP3_SEED)

#######################################################################################
# Bibliography (sphinxcontrib-bibtex ships with jupyter-book). Cite with {cite}`key`.
bibtex_bibfiles:
  - book/references.bib

#######################################################################################
html:
  # The repository button is shown when repository.url is set (book/_ext/prp3_course.py).
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  # The address of the published reader site (e.g. https://ORG.github.io/REPO); the
  # notebook editions link the appendices there (plain text while it is empty).
  baseurl: ""
  extra_footer: |
    <p>Text and figures: <a href="https://creativecommons.org/licenses/by/4.0/">CC BY 4.0</a>;
    code (prp3lib, the notebooks' cells, the tools): MIT licence. See LICENSE and
    LICENSE-CODE in the repository; cite with CITATION.cff.</p>

# The ONE setting of the launch routes: the book's GitHub repository, e.g.
# https://github.com/ORG/REPO. Empty: no repository button, no launch button (the
# build says so once), and the notebooks' first cell cannot install prp3lib.
# Set, it drives the repository button, the Binder / Colab / JupyterHub buttons
# and that install cell (tools/bookconfig.py, book/_ext/prp3_course.py).
repository:
  url: ""
  path_to_book: ""
  branch: main

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: "https://mybinder.org"
  colab_url: "https://colab.research.google.com"
  jupyterhub_url: ""  # your institution's JupyterHub (with nbgitpuller), or "" for no button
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
    # statements' numbers for PRP3_SEED, launch buttons from repository.url, edition notebooks
    prp3_course: book/_ext
    # print CSS; the single-page build of the PDF edition (tools/pdf.py, book/_ext/prp3_print.py)
    prp3_print: book/_ext
  # merge the settings below into jupyter-book's (keeps repository/launch options)
  recursive_update: true
  config:
    prp3_edition: reader      # which notebooks the pages link to (book/_ext/prp3_course.py)
    # the branch the sites are published on (`make pages`, then ghp-import); Colab and the
    # student site's launch buttons open the published notebooks there
    prp3_pages_branch: gh-pages
    html_theme_options:
      use_download_button: true   # .ipynb of the page's edition, .md source, or print to PDF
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

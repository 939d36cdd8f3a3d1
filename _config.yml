# Jupyter Book 1.x configuration (jupyter-book>=1.0.4,<2). Build with `make book`.
title: "wecode: Wind Energy Explained, in code"
author: the wecode contributors
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv/*", ".pytest_cache/*", ".git/*", ".ci/*", ".cache/*", "requirements/*", "_build/*", "notebooks/*", "tests/*", "benchmarks/*", "wecode/*",
                   "README.md", "book/_ext/*", "node_modules/*", ".cache/*", "**.ipynb_checkpoints"]

execute:
  execute_notebooks: force   # every chapter is executed at every build
  timeout: 600
  allow_errors: false
  stderr_output: error       # anything written to stderr by a chapter fails the build

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist, substitution]

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_download_button: false   # not committed; no launch or download buttons
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  colab_url: ""
  thebe: false

latex:
  latex_documents:
    targetname: wecode.tex

bibtex_bibfiles:
  - book/references.bib

sphinx:
  extra_extensions:
    - sphinx_exercise
    - numpydoc
  local_extensions:
    wecode_book: book/_ext
    wecode_api: book/_ext
  config:
    nitpicky: true
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    html_static_path: ["book/_static"]
    mathjax_path: "mathjax/tex-mml-chtml.js"
    mathjax3_config:
      tex:
        tags: none
    html_context:
      default_mode: light
    html_show_sourcelink: false
    suppress_warnings: []

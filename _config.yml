# Jupyter Book 1.x configuration (jupyter-book>=1.0.4,<2). Build with `make book`.
title: "wecode: Wind Energy Explained, in code"
author: the wecode contributors
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv/*", ".venv-min/*", ".venv-wheel/*", "build/*", ".pytest_cache/*", ".git/*", ".ci/*", ".cache/*", "requirements/*", "_build/*", "notebooks/*", "tests/*", "benchmarks/*", "wecode/*",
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
  use_download_button: false   # Jupyter Book 1.0.4 does not pass this on: see html_theme_options below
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
  # Merge `config` into what Jupyter Book computes (instead of replacing whole dicts), so that
  # html_theme_options below adds use_download_button to the theme options built from `html:`.
  recursive_update: true
  extra_extensions:
    - sphinx_exercise
    - numpydoc
  local_extensions:
    wecode_book: book/_ext
    wecode_math: book/_ext
    wecode_search: book/_ext
    wecode_api: book/_ext
    wecode_exercises: book/_ext
    wecode_equations: book/_ext
  config:
    nitpicky: true
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    html_static_path: ["book/_static"]
    # The theme's templates that wecode overrides (accessibility; see the files).
    templates_path: ["book/_templates"]
    # Layout for any screen and for print (display math scrolls in its own box, code fits the
    # column, print wraps code); see the comments in the files.
    html_css_files: ["wecode.css"]
    html_js_files: ["wecode.js"]
    # Figures carry their own numbers in the caption ("Figure 3.33", "Figure W3.1"); Sphinx's
    # automatic "Fig. N" (numfig is forced on by sphinx-exercise, which numbers exercises with
    # it) is printed as nothing ("%.0s" formats the number as an empty string) and hidden by
    # wecode.css.  Cross-reference figures by label with explicit text: [Figure 3.33](fig-3-33).
    numfig_format:
      figure: "%.0s"
    # Math is typeset when the book is built (book/_ext/wecode_math.py): KaTeX from PyPI, run
    # in QuickJS with options that fail the build on a TeX error; the pages carry HTML + MathML,
    # no math script.
    html_math_renderer: wecode_katex
    html_context:
      default_mode: light
    html_show_sourcelink: false
    html_theme_options:
      use_download_button: false   # no .md/.ipynb/.pdf download menu (the book links its notebooks)
    # myst-parser 3 warns "No footnote definitions found" for every {footcite} (it looks only
    # for Markdown footnote definitions; sphinxcontrib-bibtex makes the footnotes itself in
    # {footbibliography}).  A footcite without an entry still fails (bibtex's own warning).
    suppress_warnings: ["myst.footnote"]
    # ... and it would end such a page with a transition (a docutils error).
    myst_footnote_transition: false

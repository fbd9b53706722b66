# Jupyter Book 1 configuration. Chapter order lives in _toc.yml only.
title: Understanding Quaternions
author: The Understanding Quaternions team
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, .venv, README.md, .ci, tests, benchmarks, src, "**.ipynb_checkpoints", .pytest_cache, .hypothesis,
                   .benchmarks, .make, book/_static, book/_ext, book/_templates]

execute:
  execute_notebooks: cache
  timeout: 300
  allow_errors: false

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution

repository:
  url: https://github.com/understanding-quaternions/book
  path_to_book: ""
  branch: main

html:
  # The published site's address (GitHub Pages of the repository above). Set it once here: the
  # notebooks' first cell installs quatbook from <baseurl>/python/, and pages name it as canonical.
  baseurl: https://understanding-quaternions.github.io/book/
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  favicon: book/_static/favicon.svg   # a local icon (else browsers ask for /favicon.ico)

# Launch buttons (plain links: nothing is fetched until a reader clicks one). A teacher sets
# jupyterhub_url to the class hub, e.g. https://hub.example.edu; empty hides that button.
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: https://mybinder.org
  colab_url: https://colab.research.google.com
  jupyterhub_url: ""
  thebe: false

sphinx:
  recursive_update: true   # config: below adds to Jupyter Book's settings (html_theme_options) instead of replacing them
  # book/_ext/offline_assets.py: a build warning for anything remote.
  local_extensions:
    offline_assets: book/_ext
    notebook_downloads: book/_ext   # teacher/student .ipynb per chapter, download links (issue 6)
    equation_index: book/_ext       # a build error for any equation the index does not truthfully cover (issue 11)
    lean_theme: book/_ext           # no fontawesome.js, a subset icon font, search scripts on search.html only
    search_from_disk: book/_ext     # search.html opened from disk: result titles, no fetch errors
    a11y_fixes: book/_ext           # hidden code cells' toggles named by their visible text (axe)
    meta_description: book/_ext     # <meta name="description"> from each page's first paragraph
    static_maths: book/_ext         # maths typeset at build time: no MathJax script in the pages
    student_edition: book/_ext      # quatbook_edition: student leaves the solutions out (make book builds both)
    api_reference: book/_ext        # the API part (book/api/): docstrings' "eq. N" linked to the chapters, quatbook.X names
  extra_extensions:
    - sphinx_exercise
    # The API reference (book/api/, one page per core module: a title and an automodule directive).
    - sphinx.ext.autodoc
    - sphinx.ext.viewcode           # "[source]" beside each entry: the module's source as a page of the book (_modules/)
    - numpydoc                      # the docstrings' Parameters/Returns/Raises/Notes/Examples sections
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    math_numfig: true
    numfig: true
    numfig_secnum_depth: 0   # equations keep the article's numbers, (1) … (103), book-wide
    # The book works offline: every script, font and style sheet is served by the book itself.
    html_static_path: [book/_static]
    templates_path: [book/_templates]             # layout.html: the theme's page less unused scripts
    html_css_files: [quatbook.css]                # book/_static/quatbook.css: wide tables scroll on phones, print
    html_js_files: [quatbook.js]                  # book/_static/quatbook.js: scrolling code blocks are tab stops
    html_context: {default_mode: auto}           # light/dark/auto; empty is a console error
    html_theme_options:
      navbar_persistent: []   # the theme's top bar held a second search field (the sidebar has one)
    # The maths is typeset when the book is built (book/_ext/static_maths.py runs MathJax 3.2.2 in
    # Node: TeX with the ams and boldsymbol packages, CommonHTML output, hidden MathML for screen
    # readers), so pages load no MathJax script and their text does not move as formulas arrive.
    html_math_renderer: static_mathjax
    nb_ipywidgets_js: {}                         # no require.js or widget manager from a CDN
    # An output with nothing renderable still warns (mystnb.mime_priority).
    # An explorable (quatbook.explorables) is a widget in a notebook and its text/html in the book:
    # the same module on a model in the page, so the widget view is never rendered here.
    nb_mime_priority_overrides: [[html, application/vnd.jupyter.widget-view+json, null]]
    suppress_warnings: [mystnb.unknown_mime_type]
    # The API reference (book/api/; book/_ext/api_reference.py). Each page documents its module's
    # public names (its __all__ when it has one) in source order, with their signatures.
    autodoc_default_options: {members: true, member-order: bysource}
    autodoc_typehints: signature
    add_function_parentheses: false   # a chapter's `slerp` linked stays `slerp`, not `slerp()`
    add_module_names: false           # entries read from_axis_angle(axis, angle): the page is the module
    numpydoc_show_class_members: false   # autodoc documents the methods; no autosummary stubs
    numpydoc_attributes_as_param_list: false
    # Types in Parameters/Returns link when they name one of the book's own classes (these aliases);
    # every other word (array_like, ndarray, float, "shape (..., 4)") stays plain text
    # (numpydoc_xref_ignore = "all", set in api_reference.py). That also turns off numpydoc's links
    # to Python's and NumPy's docs: the book has no network to fetch their inventories (no
    # intersphinx), so those links could not resolve under -n.
    numpydoc_xref_param_type: true
    numpydoc_xref_aliases:
      Quaternion: quatbook.quaternion.Quaternion
      ComplexNumber: quatbook.complex_plane.ComplexNumber
      Verified: quatbook.symbolic.Verified
    # Classes of other libraries named in signatures (``-> np.ndarray``): with no intersphinx they
    # have no entry to link to. Everything else a reference names must resolve (-n).
    nitpick_ignore:
      - [py:class, numpy.ndarray]
      - [py:class, sympy.algebras.quaternion.Quaternion]

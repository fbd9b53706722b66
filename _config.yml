# Jupyter Book 1 configuration. Chapter order lives in _toc.yml only.
title: Understanding Quaternions
author: The Understanding Quaternions team
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, README.md, .ci, tests, benchmarks, src, "**.ipynb_checkpoints"]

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
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false

# Launch buttons (plain links: nothing is fetched until a reader clicks one). A teacher sets
# jupyterhub_url to the class hub, e.g. https://hub.example.edu; empty hides that button.
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: https://mybinder.org
  colab_url: https://colab.research.google.com
  jupyterhub_url: ""
  thebe: false

sphinx:
  local_extensions:
    notebook_downloads: book/_ext   # teacher/student .ipynb per chapter, download links (issue 6)
  extra_extensions:
    - sphinx_exercise
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    math_numfig: true
    numfig: true

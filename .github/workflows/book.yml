# Build both editions of the book, run the tests, and publish the teacher edition to GitHub Pages.
#
# The jobs run in Debian's Python image, like the project's own CI (.ci/run, on Debian): make installs
# Debian's chromium (for the figures' posters and the browser tests) with apt-get, which needs root,
# and the image runs as root.
# The student edition (no solutions) is kept as an artifact, "student-edition", for whoever
# publishes it elsewhere (see the teacher's guide, "Publishing your own copy of the book").
# Each edition is built once: the test job runs `make test` on the build job's _build (the artifact
# "book-build"), which the tests use as it is ($QUATBOOK_HTML), without building either edition again.
name: Book

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: pages-${{ github.ref }}
  cancel-in-progress: true

jobs:
  build:
    runs-on: ubuntu-latest
    container: python:3.11-bookworm
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4   # Debian's own Node is 18; MathJax and the workflow parser want 20
        with:
          node-version: 20
      - name: Build the teacher and student editions (make book)
        run: make book
      - name: Make the autograded assignments (make assignments)
        run: make assignments
      - uses: actions/upload-pages-artifact@v3
        with:
          path: _build/html
      - uses: actions/upload-artifact@v4
        with:
          name: student-edition
          path: _build/student/_build/html
      - uses: actions/upload-artifact@v4
        with:
          name: assignments
          path: _build/assignments
      - uses: actions/upload-artifact@v4   # both editions, for the test job
        with:
          name: book-build
          path: |
            _build/html
            _build/student/_build/html
          retention-days: 1

  test:
    needs: build
    runs-on: ubuntu-latest
    container: python:3.11-bookworm
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
      - uses: actions/download-artifact@v4   # the build job's _build/html and _build/student/_build/html
        with:
          name: book-build
          path: _build
      - name: Run every test (make test) on the build job's book
        run: make test
        env:
          CI: "true"
          QUATBOOK_HTML: _build/html

  deploy:
    if: github.event_name != 'pull_request' && github.ref == 'refs/heads/main'
    needs: [build, test]
    runs-on: ubuntu-latest
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4

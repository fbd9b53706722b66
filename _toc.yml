# The one place that sets chapter order.
format: jb-book
root: book/intro

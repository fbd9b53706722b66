"""Figures and sliders, one module per concept of the book.

Each module holds the matplotlib drawings, the ipywidgets for live notebooks
and the plotly slider figures for the kernel-free HTML book of its chapters.
"""

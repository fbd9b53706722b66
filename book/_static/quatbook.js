/* The book's own script (few lines on purpose; the theme does the rest). */

/* A code block or output that scrolls sideways must be reachable with the keyboard (a tab stop,
   WCAG 2.1.1). The theme makes those it finds scrollable a tab stop, but not a block inside a
   collapsed code cell or solution, which has no size when the theme looks: watch every block's
   size, and decide again when it changes (opened, or the window resized), by the theme's rule. */
document.addEventListener("DOMContentLoaded", () => {
  const tabStops = new ResizeObserver((entries) => {
    for (const { target } of entries) {
      const scrolls = target.scrollWidth > target.clientWidth || target.scrollHeight > target.clientHeight;
      target.tabIndex = scrolls ? 0 : -1;
    }
  });
  document.querySelectorAll("pre, .cell_output > .output, .pst-scrollable-table-container")
    .forEach((block) => tabStops.observe(block));
  /* A display formula too wide for the column (on a phone) scrolls inside its MathJax container,
     which MathJax makes later, as the formula nears the screen: its block's size changes then. */
  const wideFormulas = new ResizeObserver((entries) => {
    for (const { target } of entries) {
      for (const formula of target.querySelectorAll('mjx-container[display="true"]')) {
        formula.tabIndex = formula.scrollWidth > formula.clientWidth + 1 ? 0 : -1;
      }
    }
  });
  document.querySelectorAll("div.math, .text_latex").forEach((block) => wideFormulas.observe(block));
});

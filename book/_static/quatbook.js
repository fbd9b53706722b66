/* The book's own script (few lines on purpose; the theme does the rest). */

/* A block that scrolls sideways must be reachable with the keyboard (a tab stop, WCAG 2.1.1):
   a code block or output, a wide table, or a display formula wider than a phone's column.
   The theme makes those it finds scrollable a tab stop, but not a block inside a collapsed code
   cell or solution, which has no size when the theme looks: every block's size is watched, and
   decided again when it changes (opened, or the window resized). All sizes are read before any
   tab stop is set, so the browser lays the page out once, not once per block. This replaces the
   theme's own pass over the same blocks, which set each one's tab stop in turn (book/_ext/lean_theme.py). */
const THEME_TAB_STOP_BLOCKS = "pre, .nboutput > .output_area, .cell_output > .output, .jp-RenderedHTMLCommon, .pst-scrollable-table-container";
document.addEventListener("DOMContentLoaded", () => {
  const scrolls = (e) => e.scrollWidth > e.clientWidth + 1 || e.scrollHeight > e.clientHeight + 1;
  const setTabStops = (elements) => {
    const wanted = elements.map((e) => (scrolls(e) ? "0" : "-1"));
    elements.forEach((e, n) => { if (e.getAttribute("tabindex") !== wanted[n]) e.setAttribute("tabindex", wanted[n]); });
  };
  /* A block with no size yet is hidden, or in a section the browser has not laid out yet (see
     content-visibility in quatbook.css): it stays a tab stop until it is laid out and found not
     to scroll, so that the keyboard can always reach it. */
  const shown = (entries) => entries.filter((entry) => entry.contentRect.width > 0).map((entry) => entry.target);
  const blocks = new ResizeObserver((entries) => setTabStops(shown(entries)));
  const formulas = new ResizeObserver((entries) => setTabStops(shown(entries).flatMap(
    (block) => Array.from(block.querySelectorAll('mjx-container[display="true"]')))));
  document.querySelectorAll(THEME_TAB_STOP_BLOCKS).forEach((block) => {
    block.setAttribute("tabindex", "0");
    blocks.observe(block);
  });
  document.querySelectorAll("div.math, .text_latex").forEach((block) => {
    block.querySelectorAll('mjx-container[display="true"]').forEach((formula) => formula.setAttribute("tabindex", "0"));
    formulas.observe(block);
  });
});

/* The launch menu (Binder, Colab, a JupyterHub) opens the chapter's notebook on a server out on the
   network: offline it cannot work, so it is hidden while the browser is offline, and in a copy of the
   book opened from disk (file://), and it comes back when the network does. */
const showLaunchMenuWhereItWorks = () => {
  const works = navigator.onLine && location.protocol !== "file:";
  document.querySelectorAll(".dropdown-launch-buttons").forEach((menu) => { menu.style.display = works ? "" : "none"; });
};
document.addEventListener("DOMContentLoaded", showLaunchMenuWhereItWorks);
window.addEventListener("online", showLaunchMenuWhereItWorks);
window.addEventListener("offline", showLaunchMenuWhereItWorks);

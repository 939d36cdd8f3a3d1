// wecode book: before printing, scale any display equation that is wider than the column so
// that it fits the page (on screen it scrolls inside its own box instead); undo after printing.
(function () {
  "use strict";
  const sel = ".katex-display";
  function fit() {
    document.querySelectorAll(sel).forEach(function (c) {
      c.style.zoom = "";
      const need = c.scrollWidth, have = c.clientWidth;
      if (have > 0 && need > have + 1) { c.style.zoom = String(Math.max(0.5, have / need)); }
    });
  }
  function unfit() { document.querySelectorAll(sel).forEach(function (c) { c.style.zoom = ""; }); }
  window.addEventListener("beforeprint", fit);
  window.addEventListener("afterprint", unfit);
  if (window.matchMedia) {
    const mq = window.matchMedia("print");
    const on = function (e) { if (e.matches) { fit(); } else { unfit(); } };
    if (mq.addEventListener) { mq.addEventListener("change", on); }
  }
})();

// wecode book: a display equation wider than its column scrolls in its own box; such a box can
// be reached and scrolled with the keyboard (WCAG 2.1.1; axe's scrollable-region-focusable),
// and says what it is.  Boxes that fit take no tab stop.
(function () {
  "use strict";
  function tabStops() {
    document.querySelectorAll(".katex-display").forEach(function (box) {
      if (box.scrollWidth > box.clientWidth + 1) {
        if (!box.hasAttribute("tabindex")) {
          box.setAttribute("tabindex", "0");
          box.setAttribute("role", "group");
          box.setAttribute("aria-label", "Equation (scrolls sideways)");
        }
      } else if (box.getAttribute("role") === "group") {
        box.removeAttribute("tabindex");
        box.removeAttribute("role");
        box.removeAttribute("aria-label");
      }
    });
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", tabStops);
  } else { tabStops(); }
  window.addEventListener("resize", tabStops);
})();

// wecode book: before printing, scale any display equation that is wider than the column so
// that it fits the page (on screen it scrolls inside its own box instead); undo after printing.
(function () {
  "use strict";
  const sel = 'mjx-container[jax="CHTML"][display="true"]';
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

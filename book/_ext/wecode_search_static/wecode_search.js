/* wecode: let the search page find equations by number (see book/_ext/wecode_search.py).
 * "(3.145)", "Eq. 3.145", "equation (4.58)", "eq-3-145" become "3.145", which matches the
 * index entry that each page showing the equation carries. */
(function () {
  "use strict";
  const EQUATION = /^\s*(?:eq(?:uation)?s?[.\-]?\s*)?\(?\s*(\d+)\s*[.\-]\s*(\d+[a-z]?)\s*\)?\s*$/i;

  function normalise(query) {
    const m = String(query).match(EQUATION);
    return m ? m[1] + "." + m[2].toLowerCase() : query;
  }

  function install() {
    if (typeof Search === "undefined" || Search._wecodeEquationNumbers) return false;
    const query = Search.query;
    Search.query = (q) => query(normalise(q));
    Search._wecodeEquationNumbers = true;
    return true;
  }

  window.wecodeNormaliseQuery = normalise;
  if (!install()) document.addEventListener("DOMContentLoaded", install);
})();

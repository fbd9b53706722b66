// The namespace f that the compiled formulas of quatbook.formulas take first, in JavaScript:
// the twin of quatbook.kinds.Float (plain float64 numbers), one line per elementary function.
// Every formula is compiled from the core's Python source (quatbook/explorables/javascript.py);
// only these elementary functions are written here, and tests/test_formulas_in_javascript.py
// checks them, with every formula, against the Python core in Node.
const f = {
  sqrt: Math.sqrt, sin: Math.sin, cos: Math.cos, exp: Math.exp, abs: Math.abs, pi: Math.PI,
  hypot: (...values) => Math.hypot(...values),
  atan2: Math.atan2,
  where: (condition, a, b) => (condition ? a : b),
  // 0 and −0 are zero; NaN is not (Python's `not value` for a float)
  is_zero: (value) => value === 0,
  // copysign(1, value): −1 for negative numbers and for −0
  sign: (value) => (value < 0 || Object.is(value, -0) ? -1 : 1),
  cancellation_sign: (value) => (value < 0 || Object.is(value, -0) ? -1 : 1),
  largest: (...values) => Math.max(...values.map(Math.abs)),
  nonnegative: (value) => (value > 0 ? value : 0),
  angle: (x, y, r) => Math.atan2(y, x),
  log_near_one: (x, xMinus1) => (0.5 < x && x < 2 ? Math.log1p(xMinus1) : Math.log(x)),
};

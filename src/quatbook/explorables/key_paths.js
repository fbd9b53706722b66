// SQUAD and piecewise slerp through keys, shared by chapter 7's figure and chapter 9's: the keys made
// continuous (make_continuous), the control points of eq. 101 (the compiled formula squad_control_point),
// and the two paths as functions of u (the compiled formulas squad, eq. 103, and slerp, eq. 98).

/** A key as a unit quaternion. It is divided by its largest component first, as the Python boundary
 *  brings a key into range: one set from a notebook as [1e-300, 1e-300, 0, 0] neither underflows nor overflows. */
const unitKey = (key) => normalized(f, ...key.map((c) => c / f.largest(...key)));

/** The keys as unit quaternions with consecutive dot products ≥ 0 (make_continuous, §7.1.4). */
function continuous(keys) {
  const out = [];
  for (const key of keys) {
    const q = unitKey(key);
    out.push(out.length && dot(f, ...out[out.length - 1], ...q)[0] < 0 ? q.map((c) => -c) : q);
  }
  return out;
}

/** The two paths through the keys, as functions of u ∈ [0, n − 1] (segment i from key i to key i + 1). */
function paths(keys) {
  const q = continuous(keys);
  const controls = q.map((key, i) => (i === 0 || i === q.length - 1 ? key : squad_control_point(f, ...q[i - 1], ...key, ...q[i + 1])));
  const segment = (u) => { const i = Math.min(Math.floor(u), q.length - 2); return [i, u - i]; };
  return {
    squad: (u) => { const [i, t] = segment(u); return squad(f, ...q[i], ...q[i + 1], ...controls[i], ...controls[i + 1], t); },
    slerp: (u) => { const [i, t] = segment(u); return slerp(f, ...q[i], ...q[i + 1], t); },
  };
}

const SUBSCRIPTS = "₀₁₂₃₄₅₆₇₈₉";

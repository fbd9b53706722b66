"""The article's equations, one plain function each.

Every function here takes components (numbers) and returns a tuple of components, computed
with ``+ − × ÷`` and the elementary functions of the namespace ``f`` it is handed first:
``f.sqrt``, ``f.sin``, ``f.cos``, ``f.atan2``, ``f.exp``, ``f.log1p``, ``f.where`` … of one of
the kinds in :mod:`quatbook.kinds`. So the same function computes with Python floats, with
numpy arrays (a whole batch at once) and with sympy expressions, and the book proves its
identities on the very code that computes its numbers.

The rules that keep them readable, and compilable to JavaScript for the HTML book
(``tests/test_formulas.py`` checks them):

* no kind tests, no validation, no numpy, no exceptions: the boundary
  (:mod:`quatbook.boundary`) reads and checks the arguments before a formula runs, and
  checks its results after;
* no ``if`` on the data: ``f.where(condition, a, b)`` chooses, and both a and b are computed,
  so a denominator that may be zero is first made safe (``f.where(f.is_zero(n), 1, n)``);
  an ``if`` may only read a configuration (the axes of an Euler sequence);
* only plain Python: assignments, arithmetic, calls, tuples and indexing.

Read each as its equation; the docstring names it.
"""


# ================================================================ complex numbers (§2–4)
def complex_sum(f, a1, b1, a2, b2):
    """(a₁ + b₁i) + (a₂ + b₂i) = (a₁ + a₂) + (b₁ + b₂)i (eq. 5)."""
    return a1 + a2, b1 + b2


def complex_difference(f, a1, b1, a2, b2):
    """(a₁ + b₁i) − (a₂ + b₂i) = (a₁ − a₂) + (b₁ − b₂)i (eq. 6)."""
    return a1 - a2, b1 - b2


def complex_scaled(f, factor, a, b):
    """λ(a + bi) = λa + λbi (eq. 7)."""
    return factor * a, factor * b


def complex_product(f, a1, b1, a2, b2):
    """(a₁ + b₁i)(a₂ + b₂i) = (a₁a₂ − b₁b₂) + (a₁b₂ + b₁a₂)i (eq. 8), from i² = −1."""
    return a1 * a2 - b1 * b2, a1 * b2 + b1 * a2


def complex_square(f, a, b):
    """(a + bi)² = (a² − b²) + 2abi (eq. 9)."""
    return a * a - b * b, 2 * a * b


def complex_conjugate(f, a, b):
    """The conjugate z* = a − bi (eq. 10)."""
    return a, -b


def complex_absolute_squared(f, a, b):
    """z z* = a² + b² (eq. 11)."""
    return (a * a + b * b,)


def complex_absolute(f, a, b):
    """|z| = √(z z*) = √(a² + b²) (eq. 12)."""
    return (f.sqrt(a * a + b * b),)


def complex_quotient(f, a1, b1, a2, b2):
    """z₁/z₂ = (a₁a₂ + b₁b₂)/(a₂² + b₂²) + (b₁a₂ − a₁b₂)/(a₂² + b₂²) i (eq. 13): above and below times z₂*."""
    denominator = a2 * a2 + b2 * b2
    return (a1 * a2 + b1 * b2) / denominator, (b1 * a2 - a1 * b2) / denominator


def complex_matrix(f, a, b):
    """The 2×2 real matrix [[a, −b], [b, a]] that multiplies like z = a + bi (the form in eq. 23), row by row."""
    return a, -b, b, a


def rotor(f, theta):
    """The rotor q = cos θ + i sin θ (eq. 21), a unit complex number."""
    return f.cos(theta), f.sin(theta)


def complex_rotated(f, a, b, theta):
    """z q, z turned by θ about the origin (eq. 22): (a cos θ − b sin θ) + (a sin θ + b cos θ)i."""
    c, s = f.cos(theta), f.sin(theta)
    return a * c - b * s, a * s + b * c


# ================================================================ quaternions (§5)
def quaternion_sum(f, sa, xa, ya, za, sb, xb, yb, zb):
    """q_a + q_b = [s_a + s_b, a + b] (eq. 30)."""
    return sa + sb, xa + xb, ya + yb, za + zb


def quaternion_difference(f, sa, xa, ya, za, sb, xb, yb, zb):
    """q_a − q_b = [s_a − s_b, a − b] (eq. 30)."""
    return sa - sb, xa - xb, ya - yb, za - zb


def scalar_multiple(f, factor, s, x, y, z):
    """λq = [λs, λv] (eq. 42)."""
    return factor * s, factor * x, factor * y, factor * z


def itself(f, s, x, y, z):
    """q itself: the formula of an argument that the boundary only checks (and scales into range, by a power of two)."""
    return s, x, y, z


def scalar_quotient(f, s, x, y, z, factor):
    """q / λ = [s/λ, v/λ] (the division of eq. 58)."""
    return s / factor, x / factor, y / factor, z / factor


def hamilton_product(f, sa, xa, ya, za, sb, xb, yb, zb):
    """The Hamilton product q_a q_b (eq. 31), which is [s_a s_b − a·b, s_a b + s_b a + a × b] (eq. 38)."""
    return (
        sa * sb - xa * xb - ya * yb - za * zb,
        sa * xb + sb * xa + ya * zb - yb * za,
        sa * yb + sb * ya + za * xb - zb * xa,
        sa * zb + sb * za + xa * yb - xb * ya,
    )


def conjugate(f, s, x, y, z):
    """The conjugate q* = [s, −v] (eq. 53)."""
    return s, -x, -y, -z


def norm_squared(f, s, x, y, z):
    """|q|² = q q* = s² + x² + y² + z² (eq. 54 and eq. 57)."""
    return (s * s + x * x + y * y + z * z,)


def norm(f, s, x, y, z):
    """The norm |q| = √(s² + x² + y² + z²) (eq. 56), by the kind's hypot, which neither overflows nor underflows."""
    return (f.hypot(s, x, y, z),)


def normalized(f, s, x, y, z):
    """The unit quaternion q / |q| (eq. 58)."""
    r = 1 / f.sqrt(s * s + x * x + y * y + z * z)
    return s * r, x * r, y * r, z * r


def inverse(f, s, x, y, z):
    """The inverse q⁻¹ = q* / |q|² (eq. 62), so that q q⁻¹ = 1 (eq. 63)."""
    r = 1 / (s * s + x * x + y * y + z * z)
    return s * r, -x * r, -y * r, -z * r


def dot(f, s1, x1, y1, z1, s2, x2, y2, z2):
    """The dot product q₁·q₂ = s₁s₂ + x₁x₂ + y₁y₂ + z₁z₂ (eq. 67)."""
    return (s1 * s2 + x1 * x2 + y1 * y2 + z1 * z2,)


def distances(f, s1, x1, y1, z1, s2, x2, y2, z2):
    """|q₁ − q₂| and |q₁ + q₂|, the two distances between q₁ and the two quaternions ±q₂ of one rotation."""
    return f.hypot(s1 - s2, x1 - x2, y1 - y2, z1 - z2), f.hypot(s1 + s2, x1 + x2, y1 + y2, z1 + z2)


def unit_vector(f, x, y, z):
    """The direction v̂ = v/|v| and the length |v| of v = (x, y, z), as (x̂, ŷ, ẑ, |v|); (0, 0, 0, 0) for v = 0.

    For numbers v is first divided by its largest component (``f.largest``; 1 for exact input), so
    that |v| of a tiny or huge v neither underflows nor overflows, and v̂ is a unit vector to the last bit.
    """
    largest = f.largest(x, y, z)
    safe = f.where(f.is_zero(largest), 1, largest)
    xs, ys, zs = x / safe, y / safe, z / safe
    length = f.sqrt(xs * xs + ys * ys + zs * zs)
    unit = f.where(f.is_zero(length), 1, length)
    return xs / unit, ys / unit, zs / unit, largest * length


def perpendicular_part(f, s1, x1, y1, z1, s2, x2, y2, z2):
    """For unit q₁, q₂: e = q₂ − (q₁·q₂) q₁, the part of q₂ at right angles to q₁, with its length and q₁·q₂.

    Returns (e₀, e₁, e₂, e₃, |e|, q₁·q₂). With Ω the angle between them (eq. 68–69), |e| = sin Ω and
    q₁·q₂ = cos Ω. Since q₁·q₁ = 1, e = d − (q₁·d) q₁ for d = q₂ − σq₁ with any σ. For numbers σ is
    the sign of q₁·q₂ (``f.cancellation_sign``), so that d is the smaller of q₂ ∓ q₁, which floating
    point computes exactly where the two nearly cancel; exactly, σ = 0 and d = q₂, as written.
    """
    cos_omega = s1 * s2 + x1 * x2 + y1 * y2 + z1 * z2
    sigma = f.cancellation_sign(cos_omega)
    d0, d1, d2, d3 = s2 - sigma * s1, x2 - sigma * x1, y2 - sigma * y1, z2 - sigma * z1
    along = s1 * d0 + x1 * d1 + y1 * d2 + z1 * d3  # q₁·d
    e0, e1, e2, e3 = d0 - along * s1, d1 - along * x1, d2 - along * y1, d3 - along * z1
    # |e|² = |d|² − (q₁·d)²: at most half of it cancels (and rounding may leave a tiny negative at e = 0)
    length = f.sqrt(f.nonnegative(d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3 - along * along))
    return e0, e1, e2, e3, length, cos_omega


def angle_between(f, s1, x1, y1, z1, s2, x2, y2, z2):
    """The angle Ω between two quaternions as 4-vectors: cos Ω = q̂₁·q̂₂ (eq. 68–69), for unit q̂₁, q̂₂.

    For numbers Ω = atan2(sin Ω, cos Ω), accurate at every angle (acos(q̂₁·q̂₂) loses half the
    digits near 0 and π); exactly, acos(q̂₁·q̂₂) as written (``f.angle``).
    """
    s1, x1, y1, z1 = normalized(f, s1, x1, y1, z1)
    s2, x2, y2, z2 = normalized(f, s2, x2, y2, z2)
    e0, e1, e2, e3, sin_omega, cos_omega = perpendicular_part(f, s1, x1, y1, z1, s2, x2, y2, z2)
    return (f.angle(cos_omega, sin_omega, 1),)


def exponential(f, s, x, y, z):
    """exp([s, v]) = e^s [cos|v|, sin|v| v̂] (eq. 92, for any quaternion).

    The article states the pure case exp([0, αv̂]) = [cos α, sin α v̂]; the factor e^s handles a
    scalar part. sin|v| v̂ is computed as (sin|v| / |v|) v, which is v where |v| = 0: exp(0) = 1.
    """
    angle = f.hypot(x, y, z)
    scale = f.exp(s)
    safe = f.where(f.is_zero(angle), 1, angle)
    weight = scale * f.where(f.is_zero(angle), 1, f.sin(angle) / safe)
    return scale * f.cos(angle), weight * x, weight * y, weight * z


def logarithm(f, s, x, y, z):
    """log q = [ln|q|, v̂ α] with α = acos(s/|q|) (eq. 93, for any non-zero quaternion).

    For a unit quaternion [cos α, sin α v̂] this is the article's [0, α v̂]. ln|q| is ½ ln|q|², and
    near |q| = 1, where unit quaternions live, ½ ln(1 + (|q|² − 1)) with |q|² − 1 = (s − 1)(s + 1) + |v|²,
    formed without cancellation (``f.log_near_one``). For numbers α = atan2(|v|, s), accurate near 0 and π. A
    negative real [s, 0] has many logarithms: this one is [ln|s|, π i].
    """
    ux, uy, uz, length = unit_vector(f, x, y, z)
    v2 = length * length
    log_norm = f.log_near_one(s * s + v2, (s - 1) * (s + 1) + v2) / 2
    alpha = f.angle(s, length, f.sqrt(s * s + length * length))
    # where v = 0 there is no v̂: a positive real has α = 0, a negative real α = π, put on i
    return log_norm, f.where(f.is_zero(length), alpha, ux * alpha), uy * alpha, uz * alpha


def power(f, s, x, y, z, t):
    """The real power q^t = exp(t log q) (eq. 91).

    With log q = [ln|q|, α v̂] (eq. 93), t log q = [t ln|q|, tα v̂], whose exponential (eq. 92) is
    e^(t ln|q|) [cos tα, sin tα v̂]. Keeping the angle tα whole (rather than forming the vector
    tα v̂ and measuring its length again) loses no digits, even where tα is large (q near −1).
    """
    ux, uy, uz, length = unit_vector(f, x, y, z)
    v2 = length * length
    log_norm = f.log_near_one(s * s + v2, (s - 1) * (s + 1) + v2) / 2
    alpha = f.angle(s, length, f.sqrt(s * s + v2))
    # where v = 0 there is no v̂: a negative real has α = π, turned about i (as log does)
    ux = f.where(f.is_zero(length), 0 * ux + 1, ux)
    scale = f.exp(t * log_norm)
    turned = scale * f.sin(t * alpha)
    return scale * f.cos(t * alpha), turned * ux, turned * uy, turned * uz


# ================================================================ rotations (§6)
def axis_angle_quaternion(f, x, y, z, angle):
    """The rotation quaternion q = [cos θ/2, sin θ/2 v̂] (eq. 88), for the axis v = (x, y, z), v̂ = v/|v|."""
    half = angle / 2
    weight = f.sin(half) / f.sqrt(x * x + y * y + z * z)
    return f.cos(half), x * weight, y * weight, z * weight


def rotated(f, s, x, y, z, vx, vy, vz):
    """The vector part of q [0, v] q⁻¹ (eq. 86–88), multiplied out.

    With q̂ = [s, u] = q/|q|, by eq. 38 twice: q [0, v] q⁻¹ = [0, (s² − u·u) v + 2 (u·v) u + 2 s (u × v)].
    Dividing q by |q| first keeps every term below 2|v|, whatever the size of q.
    """
    s, x, y, z = normalized(f, s, x, y, z)
    a = s * s - (x * x + y * y + z * z)  # s² − u·u
    b = 2 * (x * vx + y * vy + z * vz)  # 2 (u·v)
    c = 2 * s
    return (
        a * vx + b * x + c * (y * vz - z * vy),
        a * vy + b * y + c * (z * vx - x * vz),
        a * vz + b * z + c * (x * vy - y * vx),
    )


def rotation_matrix(f, s, x, y, z):
    """The 3×3 matrix R with R v = q [0, v] q⁻¹ (the matrix form of eq. 86–88), row by row.

    For |q| = 1::

        R = [[1 − 2(y² + z²),  2(xy − sz),      2(xz + sy)    ],
             [2(xy + sz),      1 − 2(x² + z²),  2(yz − sx)    ],
             [2(xz − sy),      2(yz + sx),      1 − 2(x² + y²)]]

    A non-unit q gives the same rotation: each 2 is read as 2/|q|².
    """
    two = 2 / (s * s + x * x + y * y + z * z)
    tx, ty, tz = two * x, two * y, two * z
    txx, tyy, tzz = tx * x, ty * y, tz * z
    txy, txz, tyz = tx * y, tx * z, ty * z
    tsx, tsy, tsz = tx * s, ty * s, tz * s
    return (
        1 - (tyy + tzz), txy - tsz, txz + tsy,
        txy + tsz, 1 - (txx + tzz), tyz - tsx,
        txz - tsy, tyz + tsx, 1 - (txx + tyy),
    )


def rotation_defect(f, m00, m01, m02, m10, m11, m12, m20, m21, m22):
    """How far a 3×3 matrix is from a rotation (§8): the largest entry of |R Rᵀ − I|, and |det R − 1|.

    R Rᵀ is symmetric, so its six entries on and above the diagonal are all there is to check; det R
    is the triple product of the rows, r₀ · (r₁ × r₂).
    """
    g00 = m00 * m00 + m01 * m01 + m02 * m02 - 1
    g11 = m10 * m10 + m11 * m11 + m12 * m12 - 1
    g22 = m20 * m20 + m21 * m21 + m22 * m22 - 1
    g01 = m00 * m10 + m01 * m11 + m02 * m12
    g02 = m00 * m20 + m01 * m21 + m02 * m22
    g12 = m10 * m20 + m11 * m21 + m12 * m22
    det = m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20)
    return f.largest(g00, g11, g22, g01, g02, g12), f.abs(det - 1)


def matrix_quaternion(f, m00, m01, m02, m10, m11, m12, m20, m21, m22):
    """The unit quaternion q (with s ≥ 0) whose :func:`rotation_matrix` is R, by Shepperd's method (1978).

    For a rotation R the symmetric matrix 4 q qᵀ can be read off R's entries (its diagonal is
    4s², 4x², 4y², 4z²); each of its rows is a multiple of q, and the row with the largest diagonal
    entry is the best-conditioned one. It is normalised, and turned to s ≥ 0 (q and −q are one rotation).
    """
    d0, d1, d2, d3 = 1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22
    a, b, c = m21 - m12, m02 - m20, m10 - m01  # 4sx, 4sy, 4sz
    p, q, r = m01 + m10, m02 + m20, m12 + m21  # 4xy, 4xz, 4yz
    use1 = d1 > d0
    w, x, y, z, top = f.where(use1, a, d0), f.where(use1, d1, a), f.where(use1, p, b), f.where(use1, q, c), f.where(use1, d1, d0)
    use2 = d2 > top
    w, x, y, z, top = f.where(use2, b, w), f.where(use2, p, x), f.where(use2, d2, y), f.where(use2, r, z), f.where(use2, d2, top)
    use3 = d3 > top
    w, x, y, z = f.where(use3, c, w), f.where(use3, q, x), f.where(use3, r, y), f.where(use3, d3, z)
    w, x, y, z = normalized(f, w, x, y, z)
    one = 0 * w + 1  # of R's own float type
    flip = f.where(w < 0, -one, one)
    return flip * w, flip * x, flip * y, flip * z


def axis_and_angle(f, s, x, y, z):
    """The unit axis v̂ and angle θ of q = |q| [cos θ/2, sin θ/2 v̂] (eq. 88 read backwards): (x̂, ŷ, ẑ, θ).

    θ = 2 atan2(|v|, s) ∈ [0, 2π]; the axis is (1, 0, 0) where q rotates nothing (any axis would do).
    """
    ux, uy, uz, length = unit_vector(f, x, y, z)
    turning = length > 0
    zero = 0 * s  # of q's own type
    return f.where(turning, ux, zero + 1), f.where(turning, uy, zero), f.where(turning, uz, zero), 2 * f.atan2(length, s)


def shortest_arc(f, ax, ay, az, bx, by, bz):
    """The unit quaternion of the shortest turn taking direction a onto direction b (eq. 88).

    With â, b̂ unit, the angle between them is θ = 2 atan2(|â − b̂|, |â + b̂|) and the axis is
    â × b̂ = â × (â + b̂), so eq. 88 gives q = [|â + b̂|/2, |â − b̂|/2 · n̂] with n̂ = â × (â + b̂)/|â × (â + b̂)|.
    Every piece is formed without cancellation. For opposite directions (â × b̂ = 0, b̂ = −â) any axis
    at right angles to â does: â × x̂, or â × ŷ where â is nearly along x̂.
    """
    na, nb = f.sqrt(ax * ax + ay * ay + az * az), f.sqrt(bx * bx + by * by + bz * bz)
    ax, ay, az, bx, by, bz = ax / na, ay / na, az / na, bx / nb, by / nb, bz / nb
    hx, hy, hz = ax + bx, ay + by, az + bz  # â + b̂
    dx, dy, dz = ax - bx, ay - by, az - bz  # â − b̂
    nx, ny, nz, across = unit_vector(f, ay * hz - az * hy, az * hx - ax * hz, ax * hy - ay * hx)
    opposite = f.is_zero(across)
    use_y = f.where(opposite, f.abs(ax) > 0.9, False)  # asked only where the directions are opposite
    zero = 0 * ax
    px, py, pz, _ = unit_vector(f, f.where(use_y, -az, zero), f.where(use_y, zero, az), f.where(use_y, ax, -ay))
    half_difference = f.hypot(dx, dy, dz) / 2  # hypot: |â ± b̂| may be tiny (nearly opposite or equal directions)
    return (f.hypot(hx, hy, hz) / 2, half_difference * f.where(opposite, px, nx),
            half_difference * f.where(opposite, py, ny), half_difference * f.where(opposite, pz, nz))


def rotation_angle(f, s1, x1, y1, z1, s2, x2, y2, z2):
    """The angle of the turn from orientation q₁ to orientation q₂, in [0, π].

    It is the angle of q₂ q₁⁻¹ (eq. 88 read backwards): twice the angle Ω between q̂₁ and ±q̂₂ on the
    4-sphere (eq. 68–69), taking the nearer of q₂ and −q₂, which are one rotation: 2 atan2(|e|, |q̂₁·q̂₂|)
    with e the part of q̂₂ at right angles to q̂₁; exactly, 2 acos(|q̂₁·q̂₂|).
    """
    s1, x1, y1, z1 = normalized(f, s1, x1, y1, z1)
    s2, x2, y2, z2 = normalized(f, s2, x2, y2, z2)
    e0, e1, e2, e3, sin_omega, cos_omega = perpendicular_part(f, s1, x1, y1, z1, s2, x2, y2, z2)
    return (2 * f.angle(f.abs(cos_omega), sin_omega, 1),)


def chordal_distance(f, s1, x1, y1, z1, s2, x2, y2, z2):
    """min(|q̂₁ − q̂₂|, |q̂₁ + q̂₂|): the distance between two rotations, which treats q and −q alike."""
    s1, x1, y1, z1 = normalized(f, s1, x1, y1, z1)
    s2, x2, y2, z2 = normalized(f, s2, x2, y2, z2)
    sigma = f.sign(s1 * s2 + x1 * x2 + y1 * y2 + z1 * z2)
    d0, d1, d2, d3 = s2 - sigma * s1, x2 - sigma * x1, y2 - sigma * y1, z2 - sigma * z1
    return (f.sqrt(d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3),)


def uniform_rotation(f, u1, u2, u3):
    """Shoemake's uniform random unit quaternion (Graphics Gems III, 1992) from u₁, u₂, u₃ uniform in [0, 1):
    q = [√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃], uniform on the unit 3-sphere."""
    a, b = f.sqrt(1 - u1), f.sqrt(u1)
    return a * f.sin(2 * f.pi * u2), a * f.cos(2 * f.pi * u2), b * f.sin(2 * f.pi * u3), b * f.cos(2 * f.pi * u3)


# ================================================================ interpolation (§7)
def beyond_interpolation(f, t):
    """True where |t| > 1e150, beyond which squad's weight 2t(1 − t) is no longer a finite float (a refusal)."""
    return (f.abs(t) > 1e150,)


def through_zero(f, s1, x1, y1, z1, s2, x2, y2, z2, t):
    """True where (1 − t) q̂₁ + t q̂₂ = 0, which has no direction: q̂₂ = −q̂₁ at t = ½ (the refusal of nlerp)."""
    s1, x1, y1, z1 = normalized(f, s1, x1, y1, z1)
    s2, x2, y2, z2 = normalized(f, s2, x2, y2, z2)
    s, x, y, z = lerp(f, s1, x1, y1, z1, s2, x2, y2, z2, t)
    return (f.is_zero(s * s + x * x + y * y + z * z),)


def lerp(f, s1, x1, y1, z1, s2, x2, y2, z2, t):
    """(1 − t) q₁ + t q₂ (eq. 89 applied to quaternions)."""
    u = 1 - t
    return u * s1 + t * s2, u * x1 + t * x2, u * y1 + t * y2, u * z1 + t * z2


def nlerp(f, s1, x1, y1, z1, s2, x2, y2, z2, t):
    """(1 − t) q̂₁ + t q̂₂, normalised: on the great circle of slerp, but not at constant speed."""
    s1, x1, y1, z1 = normalized(f, s1, x1, y1, z1)
    s2, x2, y2, z2 = normalized(f, s2, x2, y2, z2)
    return normalized(f, *lerp(f, s1, x1, y1, z1, s2, x2, y2, z2, t))


def shortest_nlerp(f, s1, x1, y1, z1, s2, x2, y2, z2, t):
    """:func:`nlerp` to −q₂ where q₁·q₂ < 0: the same rotation, the short way round (§7.1.4)."""
    flip = f.sign(s1 * s2 + x1 * x2 + y1 * y2 + z1 * z2)
    return nlerp(f, s1, x1, y1, z1, flip * s2, flip * x2, flip * y2, flip * z2, t)


def slerp(f, s1, x1, y1, z1, s2, x2, y2, z2, t):
    """Spherical linear interpolation, q_t = sin((1 − t)Ω)/sin Ω · q₁ + sin(tΩ)/sin Ω · q₂ (eq. 98, Ω from eq. 99).

    Evaluated in the equivalent form q_t = cos(tΩ) q̂₁ + sin(tΩ) ê, where ê = (q̂₂ − cos Ω q̂₁)/sin Ω
    is the unit quaternion at right angles to q̂₁ in the plane of q̂₁ and q̂₂ (substituting ê gives
    eq. 98 back; the book proves it). e = q̂₂ − cos Ω q̂₁ is formed without cancellation
    (:func:`perpendicular_part`), Ω = atan2(|e|, cos Ω), and the one division, by |e| = sin Ω,
    is guarded: where |e| = 0 (q̂₂ = ±q̂₁) no ê is needed, except between exactly opposite
    quaternions, where every great circle is a shortest path and the one through q̂₁ i is taken.
    """
    s1, x1, y1, z1 = normalized(f, s1, x1, y1, z1)
    s2, x2, y2, z2 = normalized(f, s2, x2, y2, z2)
    e0, e1, e2, e3, sin_omega, cos_omega = perpendicular_part(f, s1, x1, y1, z1, s2, x2, y2, z2)
    omega = f.angle(cos_omega, sin_omega, 1)
    c, s = f.cos(t * omega), f.sin(t * omega)
    degenerate = f.is_zero(sin_omega)
    w = f.where(degenerate, 0, s / f.where(degenerate, 1, sin_omega))  # sin tΩ / |e|, so that sin tΩ ê = w e
    half_turn = f.where(degenerate, s, 0)  # Ω = π (or 0, where sin tΩ = 0): ê = q̂₁ i = [−x₁, s₁, z₁, −y₁]
    return (c * s1 + w * e0 - half_turn * x1, c * x1 + w * e1 + half_turn * s1,
            c * y1 + w * e2 + half_turn * z1, c * z1 + w * e3 - half_turn * y1)


def shortest_slerp(f, s1, x1, y1, z1, s2, x2, y2, z2, t):
    """:func:`slerp` to −q₂ where q₁·q₂ < 0: the same rotation, the short way round (§7.1.4)."""
    flip = f.sign(s1 * s2 + x1 * x2 + y1 * y2 + z1 * z2)
    return slerp(f, s1, x1, y1, z1, flip * s2, flip * x2, flip * y2, flip * z2, t)


def squad_control_point(f, sp, xp, yp, zp, sk, xk, yk, zk, sn, xn, yn, zn):
    """SQUAD's control point s_i = exp(−(log(q_{i+1} q_i⁻¹) + log(q_{i−1} q_i⁻¹))/4) q_i (eq. 101).

    For the key q_i = [sk, xk, yk, zk] between its previous key q_{i−1} = [sp, …] and its next key
    q_{i+1} = [sn, …]. The right-multiplied form equals the article's q_i exp(−(log(q_i⁻¹ q_{i+1})
    + log(q_i⁻¹ q_{i−1}))/4), since log(q a q⁻¹) = q (log a) q⁻¹.
    """
    ik = inverse(f, sk, xk, yk, zk)
    ahead = logarithm(f, *hamilton_product(f, sn, xn, yn, zn, ik[0], ik[1], ik[2], ik[3]))
    behind = logarithm(f, *hamilton_product(f, sp, xp, yp, zp, ik[0], ik[1], ik[2], ik[3]))
    tangent = exponential(f, *scalar_multiple(f, -0.25, *quaternion_sum(f, *ahead, *behind)))
    return hamilton_product(f, tangent[0], tangent[1], tangent[2], tangent[3], sk, xk, yk, zk)


def squad(f, sa, xa, ya, za, sb, xb, yb, zb, sc, xc, yc, zc, sd, xd, yd, zd, t):
    """squad(q₁, q₂, s₁, s₂, t) = slerp(slerp(q₁, q₂, t), slerp(s₁, s₂, t), 2t(1 − t)) (eq. 103).

    All three slerps keep q₂ as given (no short-way flip): the curve is the one that the control
    points s_i (eq. 101) were built for.
    """
    along_keys = slerp(f, sa, xa, ya, za, sb, xb, yb, zb, t)
    along_controls = slerp(f, sc, xc, yc, zc, sd, xd, yd, zd, t)
    return slerp(f, along_keys[0], along_keys[1], along_keys[2], along_keys[3],
                 along_controls[0], along_controls[1], along_controls[2], along_controls[3], 2 * t * (1 - t))


# ================================================================ Euler angles (§8)
def coordinate_turn(f, axis, angle):
    """[cos θ/2, sin θ/2 e] for the coordinate axis e = x, y or z (``axis`` 0, 1 or 2) (eq. 88)."""
    c, s, zero = f.cos(angle / 2), f.sin(angle / 2), 0 * angle
    if axis == 0:  # the configuration, not the data
        return c, s, zero, zero
    if axis == 1:
        return c, zero, s, zero
    return c, zero, zero, s


def euler_quaternion(f, first, second, third, axis1, axis2, axis3):
    """The quaternion of three turns, first about axis1, then axis2, then axis3, each by eq. 88, multiplied by eq. 31.

    The three turns are intrinsic (each about the axes as already turned), so q = q₁ q₂ q₃; an
    extrinsic sequence is the intrinsic one with its axes and angles in reverse order.
    """
    q1 = coordinate_turn(f, axis1, first)
    q2 = coordinate_turn(f, axis2, second)
    q3 = coordinate_turn(f, axis3, third)
    q12 = hamilton_product(f, q1[0], q1[1], q1[2], q1[3], q2[0], q2[1], q2[2], q2[3])
    return hamilton_product(f, q12[0], q12[1], q12[2], q12[3], q3[0], q3[1], q3[2], q3[3])


def coordinate_rotation_matrix(f, axis, angle):
    """The 3×3 rotation by ``angle`` about the coordinate axis x, y or z (``axis`` 0, 1 or 2), row by row:
    the rotor matrix of eq. 23 in the plane of the two other axes."""
    c, s, zero = f.cos(angle), f.sin(angle), 0 * angle
    one = zero + 1
    if axis == 0:  # the configuration, not the data
        return one, zero, zero, zero, c, -s, zero, s, c
    if axis == 1:
        return c, zero, s, zero, one, zero, -s, zero, c
    return c, -s, zero, s, c, zero, zero, zero, one


def matrix_product(f, a00, a01, a02, a10, a11, a12, a20, a21, a22, b00, b01, b02, b10, b11, b12, b20, b21, b22):
    """The 3×3 matrix product A B, row by row."""
    return (a00 * b00 + a01 * b10 + a02 * b20, a00 * b01 + a01 * b11 + a02 * b21, a00 * b02 + a01 * b12 + a02 * b22,
            a10 * b00 + a11 * b10 + a12 * b20, a10 * b01 + a11 * b11 + a12 * b21, a10 * b02 + a11 * b12 + a12 * b22,
            a20 * b00 + a21 * b10 + a22 * b20, a20 * b01 + a21 * b11 + a22 * b21, a20 * b02 + a21 * b12 + a22 * b22)


def euler_matrix(f, first, second, third, axis1, axis2, axis3):
    """The rotation matrix of three intrinsic turns, R = R₁ R₂ R₃, each about a coordinate axis (§8)."""
    r1 = coordinate_rotation_matrix(f, axis1, first)
    r2 = coordinate_rotation_matrix(f, axis2, second)
    r3 = coordinate_rotation_matrix(f, axis3, third)
    return matrix_product(f, *matrix_product(f, *r1, *r2), *r3)


def wrapped_angle(f, angle):
    """The angle moved into (−π, π], for an angle in (−2π, 2π]."""
    return (f.where(angle > f.pi, angle - 2 * f.pi, f.where(angle <= -f.pi, angle + 2 * f.pi, angle)),)


def euler_angles(f, s, x, y, z, i, j, k, intrinsic, atol):
    """The three Euler angles of the unit quaternion q̂ for turns about the axes i, j, k (§8), by the
    method of Bernardes and Viollet (2022), which SciPy uses too.

    For an extrinsic sequence i, j, k (an intrinsic one is given with its axes reversed,
    ``intrinsic`` = 1): after a permutation of q's components fitted to the axes, the middle angle is
    2 atan2(√(c² + d²), √(a² + b²)) and the outer two are the sum and difference of atan2(b, a)
    and atan2(d, c). Every angle comes from an atan2, so the result is accurate right up to gimbal
    lock. Within ``atol`` of the lock (middle angle 0 or π for proper Euler sequences, ±π/2 for
    Tait–Bryan ones) only the sum or the difference of the outer angles is determined: the third is
    set to 0 and the first takes the whole turn.
    """
    s, x, y, z = normalized(f, s, x, y, z)
    v = (x, y, z)
    proper = i == k  # the configuration: a proper Euler sequence (ZXZ) or a Tait–Bryan one (ZYX)
    if proper:
        k = 3 - i - j
    parity = (i - j) * (j - k) * (k - i) / 2  # +1 for an even permutation of x, y, z, −1 for an odd one
    if proper:
        a, b, c, d = s, v[i], v[j], v[k] * parity
    else:
        a, b, c, d = s - v[j], v[i] + v[k] * parity, v[j] + s, v[k] * parity - v[i]
    middle = 2 * f.atan2(f.sqrt(c * c + d * d), f.sqrt(a * a + b * b))
    half_sum, half_difference = f.atan2(b, a), f.atan2(d, c)
    if intrinsic:
        outer, inner, locked_pi = half_sum + half_difference, half_sum - half_difference, 2 * half_difference
    else:
        outer, inner, locked_pi = half_sum - half_difference, half_sum + half_difference, -2 * half_difference
    at_zero = f.abs(middle) <= atol
    at_pi = f.abs(middle - f.pi) <= atol
    first = f.where(at_zero, 2 * half_sum, f.where(at_pi, locked_pi, outer))
    third = f.where(at_zero, 0 * inner, f.where(at_pi, 0 * inner, inner))
    if not proper:
        middle = middle - f.pi / 2
        if intrinsic:
            first = first * parity
        else:
            third = third * parity
    return wrapped_angle(f, first)[0], wrapped_angle(f, middle)[0], wrapped_angle(f, third)[0]


# ================================================================ the 3-sphere (beyond the article)
def at_the_pole(f, s, x, y, z):
    """True where q is a negative real number [s, 0] (s < 0): the pole −1 after normalising, which the
    stereographic projection sends to infinity (a refusal)."""
    ux, uy, uz, length = unit_vector(f, x, y, z)
    return (f.is_zero(f.where(f.cancellation_sign(s) < 0, length, f.sqrt(s * s + length * length) + s)),)


def stereographic_projection(f, s, x, y, z):
    """The point p = v / (1 + s) where the line from −1 through q̂ = [s, v] meets the space of pure quaternions.

    Computed as v / (|q| + s) for q = |q| q̂. Where s < 0, |q| + s loses digits to cancellation; since
    |v|² = (|q| − s)(|q| + s), the same point is v̂ (|q| − s)/|v|, which does not. Exactly, there is no
    cancellation to avoid (``f.cancellation_sign`` is 0) and the first form is used.
    """
    norm_q = f.sqrt(s * s + x * x + y * y + z * z)
    ux, uy, uz, length = unit_vector(f, x, y, z)
    negative = f.cancellation_sign(s) < 0
    distance = f.where(negative, (norm_q - s) / f.where(negative, length, 1), length / f.where(negative, 1, norm_q + s))
    return ux * distance, uy * distance, uz * distance


def inverse_stereographic_projection(f, x, y, z):
    """The unit quaternion q = [(1 − |p|²)/(1 + |p|²), 2p/(1 + |p|²)] that projects to p = (x, y, z).

    For numbers with a component beyond 1, p is first divided by its largest component m, and
    the formula is used in the form (1/m² − |p/m|²)/(1/m² + |p/m|²), so that |p|² never overflows:
    a point at 1e300 lifts to [−1, 2e-300 p̂]. Exactly, m is 1 and the formula is as written.
    """
    largest = f.largest(x, y, z)
    m = f.where(largest > 1, largest, 0 * largest + 1)  # 1 of p's own type (exactly: the sympy integer 1)
    xs, ys, zs = x / m, y / m, z / m
    r2 = xs * xs + ys * ys + zs * zs
    inverse_m2 = 1 / (m * m)
    weight = 2 / m / (inverse_m2 + r2)
    return (inverse_m2 - r2) / (inverse_m2 + r2), xs * weight, ys * weight, zs * weight


# ================================================================ kinematics (beyond the article)
def orientation_rate(f, s, x, y, z, wx, wy, wz, body):
    """The rate of change q̇ of an orientation q turning at the angular velocity ω (radians per unit time).

    q̇ = ½ ω q for ω in the world frame, q̇ = ½ q ω for ω in the body frame (``body`` = 1), with ω
    the pure quaternion [0, ω] and the products Hamilton's (eq. 31). Both come from differentiating
    q(t) = exp(½ t ω) q₀ (world) or q₀ exp(½ t ω) (body) at t = 0 (eq. 92 for exp).
    """
    if body:  # the configuration, not the data
        ds, dx, dy, dz = hamilton_product(f, s, x, y, z, 0, wx, wy, wz)
    else:
        ds, dx, dy, dz = hamilton_product(f, 0, wx, wy, wz, s, x, y, z)
    return ds / 2, dx / 2, dy / 2, dz / 2


def step_end(f, s, x, y, z, normalize):
    """The end of an integration step: q/|q| (eq. 58) when ``normalize`` = 1, q as it is when 0 (its drift kept)."""
    if normalize:  # the configuration, not the data
        return normalized(f, s, x, y, z)
    return s, x, y, z


def euler_step(f, s, x, y, z, wx, wy, wz, dt, body, normalize):
    """One forward Euler step of q̇ (:func:`orientation_rate`): q + dt q̇, then :func:`step_end`.

    With ω held over the step and Ω = ½ ω dt (a pure quaternion), this is (1 + Ω) q in the world
    frame and q (1 + Ω) in the body frame: exp(Ω) (eq. 92) cut after its first-order term.
    """
    ds, dx, dy, dz = orientation_rate(f, s, x, y, z, wx, wy, wz, body)
    return step_end(f, s + dt * ds, x + dt * dx, y + dt * dy, z + dt * dz, normalize)


def midpoint_step(f, s, x, y, z, wx, wy, wz, dt, body, normalize):
    """One explicit midpoint step (second-order Runge–Kutta) of q̇, with ω held over the step.

    Half an Euler step gives the orientation at the middle of the step, q_m = q + (dt/2) q̇(q); the
    whole step then uses the rate there: q + dt q̇(q_m), then :func:`step_end`. With Ω = ½ ω dt
    this is (1 + Ω + Ω²/2) q (world): exp(Ω) cut after its second-order term.
    """
    ds, dx, dy, dz = orientation_rate(f, s, x, y, z, wx, wy, wz, body)
    h = dt / 2
    ms, mx, my, mz = orientation_rate(f, s + h * ds, x + h * dx, y + h * dy, z + h * dz, wx, wy, wz, body)
    return step_end(f, s + dt * ms, x + dt * mx, y + dt * my, z + dt * mz, normalize)


def rk4_step(f, s, x, y, z, wx, wy, wz, dt, body, normalize):
    """One classic fourth-order Runge–Kutta step of q̇, with ω held over the step.

    k₁ = q̇(q), k₂ = q̇(q + (dt/2) k₁), k₃ = q̇(q + (dt/2) k₂), k₄ = q̇(q + dt k₃), and
    q + (dt/6)(k₁ + 2k₂ + 2k₃ + k₄), then :func:`step_end`. With Ω = ½ ω dt this is
    (1 + Ω + Ω²/2 + Ω³/6 + Ω⁴/24) q (world): exp(Ω) cut after its fourth-order term.
    """
    h = dt / 2
    a = orientation_rate(f, s, x, y, z, wx, wy, wz, body)
    b = orientation_rate(f, s + h * a[0], x + h * a[1], y + h * a[2], z + h * a[3], wx, wy, wz, body)
    c = orientation_rate(f, s + h * b[0], x + h * b[1], y + h * b[2], z + h * b[3], wx, wy, wz, body)
    d = orientation_rate(f, s + dt * c[0], x + dt * c[1], y + dt * c[2], z + dt * c[3], wx, wy, wz, body)
    w = dt / 6
    return step_end(f, s + w * (a[0] + 2 * b[0] + 2 * c[0] + d[0]), x + w * (a[1] + 2 * b[1] + 2 * c[1] + d[1]),
                    y + w * (a[2] + 2 * b[2] + 2 * c[2] + d[2]), z + w * (a[3] + 2 * b[3] + 2 * c[3] + d[3]), normalize)


def exponential_step(f, s, x, y, z, wx, wy, wz, dt, body, normalize):
    """The exact step for ω constant over the step: exp(½ ω dt) q (world) or q exp(½ ω dt) (body), then :func:`step_end`.

    exp(½ ω dt) = [cos(|ω| dt/2), sin(|ω| dt/2) ω̂] (eq. 92) is the turn by |ω| dt about ω̂ (eq. 88).
    """
    es, ex, ey, ez = exponential(f, 0 * wx, wx * dt / 2, wy * dt / 2, wz * dt / 2)
    if body:  # the configuration, not the data
        turned = hamilton_product(f, s, x, y, z, es, ex, ey, ez)
    else:
        turned = hamilton_product(f, es, ex, ey, ez, s, x, y, z)
    return step_end(f, turned[0], turned[1], turned[2], turned[3], normalize)


def step_angular_velocity(f, s1, x1, y1, z1, s2, x2, y2, z2, dt, body):
    """The angular velocity ω that takes q̂₁ to ±q̂₂ in the time dt by :func:`exponential_step`, the shorter way.

    ω = 2 log(r)/dt with r = q̂₂ q̂₁⁻¹ (world) or r = q̂₁⁻¹ q̂₂ (body, ``body`` = 1), log as in eq. 93.
    The scalar part of r is q̂₁·q̂₂ in both frames; where it is negative, −r (the same rotation, eq. 67)
    is taken, so that |ω| dt ≤ π and a sign flip between samples gives no jump of 2π.
    """
    s1, x1, y1, z1 = normalized(f, s1, x1, y1, z1)
    s2, x2, y2, z2 = normalized(f, s2, x2, y2, z2)
    if body:  # the configuration, not the data
        r = hamilton_product(f, s1, -x1, -y1, -z1, s2, x2, y2, z2)
    else:
        r = hamilton_product(f, s2, x2, y2, z2, s1, -x1, -y1, -z1)
    flip = f.sign(r[0])
    log_s, log_x, log_y, log_z = logarithm(f, flip * r[0], flip * r[1], flip * r[2], flip * r[3])
    return 2 * log_x / dt, 2 * log_y / dt, 2 * log_z / dt


# ================================================================ rotations of four dimensions (beyond the article)
def left_multiplication_matrix(f, s, x, y, z):
    """The 4×4 matrix [q]_L with [q]_L p = q p: the Hamilton product (eq. 31) read as a linear map of p.

    Its columns are q·1, q·i, q·j, q·k, row by row::

        [q]_L = [[s, −x, −y, −z],
                [x,  s, −z,  y],
                [y,  z,  s, −x],
                [z, −y,  x,  s]]
    """
    return (s, -x, -y, -z,
            x, s, -z, y,
            y, z, s, -x,
            z, -y, x, s)


def right_multiplication_matrix(f, s, x, y, z):
    """The 4×4 matrix [q]_R with [q]_R p = p q: the Hamilton product (eq. 31) read as a linear map of its left factor.

    Its columns are 1·q, i·q, j·q, k·q; it is [q]_L with the 3×3 block of the cross product
    turned round (a × b = −b × a)::

        [q]_R = [[s, −x, −y, −z],
                [x,  s,  z, −y],
                [y, −z,  s,  x],
                [z,  y, −x,  s]]
    """
    return (s, -x, -y, -z,
            x, s, z, -y,
            y, -z, s, x,
            z, y, -x, s)

// Chapter 8's rings, shared by its two figures: the three turns of the intrinsic z-y′-x″ sequence
// (yaw ψ about z, pitch β about the new y, roll φ about the newest x: the compiled formula
// euler_quaternion), each drawn as a ring about its axis in the world frame, with a handle on the
// ring where its angle has taken the ring's starting point. Dragging the handle round its ring sets
// that angle. RADII (of the rings) comes from the Python class (quatbook.plots.euler.RADII).

const RING_TONES = { yaw: "blue", pitch: "green", roll: "orange" };
const cross3 = (u, v) => [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];

/** For angles in degrees: q, the world-frame axis of each turn, where each ring's angle starts (its
 *  reference point) and where it is now (its handle), and whether the pitch is at the lock. */
function gimbalTurns(yaw, pitch, roll) {
  const [psi, beta, phi] = [yaw, pitch, roll].map(radians);
  const afterYaw = euler_quaternion(f, psi, 0, 0, 2, 1, 0), afterPitch = euler_quaternion(f, psi, beta, 0, 2, 1, 0);
  const q = euler_quaternion(f, psi, beta, phi, 2, 1, 0);
  const axes = { yaw: [0, 0, 1], pitch: rotated(f, ...afterYaw, 0, 1, 0), roll: rotated(f, ...afterPitch, 1, 0, 0) };
  const starts = { yaw: [1, 0, 0], pitch: rotated(f, ...afterYaw, 1, 0, 0), roll: rotated(f, ...afterPitch, 0, 1, 0) };
  const handles = { yaw: rotated(f, ...afterYaw, 1, 0, 0), pitch: rotated(f, ...afterPitch, 1, 0, 0), roll: rotated(f, ...q, 0, 1, 0) };
  const cosine = Math.min(1, Math.abs(dot3(axes.yaw, axes.roll)));
  // the same test as quatbook.is_gimbal_locked(β, atol=1e-6): |cos β| ≤ 1e-6
  const locked = Math.abs(Math.cos(beta)) <= 1e-6;
  // at the lock the axes span only the plane of z and the pitch axis: its normal is the lost direction
  const lost = unit_vector(f, ...cross3(axes.yaw, axes.pitch)).slice(0, 3);
  return { q, axes, starts, handles, locked, lost, between: degrees(Math.acos(cosine)) };
}

/** The angle in degrees (−180, 180] of a pointer on the ring about `axis` that starts at `start`:
 *  where the ray under the pointer meets the ring's plane (or the pointer's spot on the screen,
 *  projected on the plane, where the ring is seen edge on). */
function angleOnRing(scene, event, axis, start) {
  const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(scene.svg.getScreenCTM().inverse());
  const { right, up, toward } = scene.basis();
  const [sx, sy] = [(p.x * scene.limit) / 3, (-p.y * scene.limit) / 3];
  const onScreen = [0, 1, 2].map((n) => sx * right[n] + sy * up[n]);
  const facing = dot3(toward, axis);
  const depth = Math.abs(facing) > 0.05 ? -dot3(onScreen, axis) / facing : 0;
  const point = onScreen.map((c, n) => c + depth * toward[n]);
  return degrees(Math.atan2(dot3(point, cross3(axis, start)), dot3(point, start)));
}

/** The box, the three rings and their axes in a scene; with `frame` and `set` (name, degrees), handles
 *  that turn the rings (`names` says which; `where` ends their names). update(yaw, pitch, roll) draws them and returns gimbalTurns. */
function gimbalRings(scene, { frame = null, set = null, names = ["yaw", "pitch", "roll"], where = "" }) {
  const object = turnedObject(scene);
  const lostArrow = arrow3(scene, { tone: "purple", label: "lost", dashed: true });
  const parts = Object.fromEntries(Object.keys(RADII).map((name) => [name, {
    ring: path3(scene, { tone: RING_TONES[name] }),
    axis: arrow3(scene, { tone: RING_TONES[name], label: name, dashed: true }),
  }]));
  let turns = null, current = null;
  const handles = frame ? Object.fromEntries(names.map((name) => [name, handle(scene, frame, {
    tone: RING_TONES[name], name: `the ${name} ring${where}`, step: 1, bigStep: 15,
    dragTo: (event) => angleOnRing(scene, event, turns.axes[name], turns.starts[name]),
    moveTo: (angle) => set(name, angle),
    keys: ([dx, dy], size) => set(name, current[name] + (dx || dy) * size),
  })])) : {};
  return {
    update(yaw, pitch, roll) {
      turns = gimbalTurns(yaw, pitch, roll);
      current = { yaw, pitch, roll };
      for (const [name, { ring, axis }] of Object.entries(parts)) {
        const u = turns.axes[name], r = RADII[name];
        ring.update(Array.from({ length: 61 }, (_, n) =>
          rotated(f, ...axis_angle_quaternion(f, ...u, (n / 60) * 2 * Math.PI), ...turns.starts[name].map((c) => r * c))));
        axis.update(u.map((c) => -1.9 * c), u.map((c) => 1.9 * c));
      }
      for (const [name, control] of Object.entries(handles)) {
        control.update(turns.handles[name].map((c) => RADII[name] * c), `${decimal(current[name], 0)}°`);
      }
      lostArrow.group.style.display = turns.locked ? "" : "none";
      if (turns.locked) lostArrow.update([0, 0, 0], turns.lost.map((c) => 1.6 * c));
      object.update(turns.q);
      return turns;
    },
  };
}

/** A new value for one of the angles: yaw and roll wrap into (−180°, 180°], pitch stops at ±90°;
 *  in whole degrees, so that a drag can reach the lock exactly. */
function gimbalAngle(name, value) {
  const whole = Math.round(value);
  if (name === "pitch") return Math.max(-90, Math.min(90, whole));
  return ((((whole + 180) % 360) + 360) % 360) - 180;
}

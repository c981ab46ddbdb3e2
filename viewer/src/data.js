// Result data: a run is a set of named columns over `time`; `describe` finds in its column
// names what can be drawn (see conventions.js) and notes what cannot.
import * as C from './conventions.js';

/** One result run: columns by name, rows in time order. Grows in live mode. */
export class Run {
  constructor(name, columns, values, constants = {}) {
    this.name = name;
    this.columns = [];
    this.cols = new Map();
    this.constants = new Map();
    columns.forEach((c, j) => this.addColumn(c, values ? Array.from(values[j], (v) => (v === null ? NaN : v)) : []));
    for (const [k, v] of Object.entries(constants)) {
      if (!this.cols.has(k)) this.constants.set(k, v);
    }
    if (!this.cols.has('time')) throw new Error(`run ${name}: no "time" column`);
    this.time = this.cols.get('time');
  }
  addColumn(name, arr) {
    this.columns.push(name);
    this.cols.set(name, arr);
  }
  get length() {
    return this.time.length;
  }
  has(name) {
    return this.cols.has(name) || this.constants.has(name);
  }
  /** Value of column `name` at row `i` (constants for any row); undefined if absent. */
  at(name, i) {
    const c = this.cols.get(name);
    if (c) return c[i];
    return this.constants.get(name);
  }
  /** Row shown at time t: the last row with time <= t (the first row before the start). */
  index(t) {
    const tm = this.time;
    if (tm.length === 0) return -1;
    let lo = 0;
    let hi = tm.length - 1;
    if (t >= tm[hi]) return hi;
    if (t <= tm[0]) return 0;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (tm[mid] <= t + 1e-12) lo = mid;
      else hi = mid;
    }
    return lo;
  }
  /** Append one row (live mode); names not yet known become new columns (NaN before). */
  append(row) {
    const n = this.length;
    for (const [k, v] of Object.entries(row)) {
      if (!this.cols.has(k)) this.addColumn(k, new Array(n).fill(NaN));
    }
    for (const [k, arr] of this.cols) arr.push(k in row && row[k] !== null ? Number(row[k]) : NaN);
  }
}

function vec(run, base, idx) {
  const names = idx.map((k) => `${base}[${k}]`);
  return names.every((n) => run.has(n)) ? names : null;
}

function mat(run, base, i, ks) {
  const names = ks.map((k) => `${base}[${i},${k}]`);
  return names.every((n) => run.has(n)) ? names : null;
}

/** Largest i such that `base[1..i]` (or `base[1..i,k]`) all exist. */
function count(run, test) {
  let n = 0;
  while (test(n + 1)) n += 1;
  return n;
}

/**
 * What a run lets the viewer draw: joints (origins, axes, angles, torques by source, flags),
 * topology, tips, force groups, the profile, and notes on what is missing.
 */
export function describe(run) {
  const notes = [];
  const nJoints = count(run, (i) => mat(run, C.ORIGIN, i, [1, 2, 3]) !== null);
  const d = { nJoints, joints: [], parents: [], forces: [], tips: new Map(), notes };
  const profile = C.PROFILES.find((p) => p.match(d)) || null;
  d.profile = profile;
  if (nJoints === 0) {
    notes.push(`no joint origins (columns ${C.ORIGIN}[i,k]): nothing to pose`);
  }
  // Torque sources present.
  const sources = new Set();
  const re = new RegExp(`^${C.TORQUE_PREFIX}([A-Za-z0-9_]+)\\[(\\d+)\\]$`);
  for (const c of run.columns) {
    const m = re.exec(c);
    if (m) sources.add(m[1]);
  }
  d.sources = [...sources];
  let anyQuat = false;
  for (let i = 1; i <= nJoints; i += 1) {
    const name = profile && profile.jointNames[i - 1] ? profile.jointNames[i - 1] : `joint ${i}`;
    const quat = mat(run, C.ORIENTATION, i, [1, 2, 3, 4]);
    anyQuat = anyQuat || quat !== null;
    const torques = {};
    for (const s of d.sources) {
      const c = `${C.TORQUE_PREFIX}${s}[${i}]`;
      if (run.has(c)) torques[s] = c;
    }
    const lim = C.TORQUE_LIMIT.map((b) => `${b}[${i}]`).find((c) => run.has(c)) || null;
    const limSrc = C.TORQUE_LIMIT_SOURCE.map((s) => torques[s]).find(Boolean) || null;
    d.joints.push({
      i,
      name,
      origin: mat(run, C.ORIGIN, i, [1, 2, 3]),
      quat,
      q: run.has(`${C.ANGLE}[${i}]`) ? `${C.ANGLE}[${i}]` : null,
      qd: run.has(`${C.VELOCITY}[${i}]`) ? `${C.VELOCITY}[${i}]` : null,
      torques,
      limit: run.has(`${C.LIMIT_ACTIVE}[${i}]`) ? `${C.LIMIT_ACTIVE}[${i}]` : null,
      broken: run.has(`${C.BROKEN}[${i}]`) ? `${C.BROKEN}[${i}]` : null,
      torqueLimit: lim && limSrc ? { limit: lim, torque: limSrc } : null,
    });
  }
  if (nJoints > 0 && !anyQuat) notes.push(`no link orientations (${C.ORIENTATION}[i,k]): torques drawn without axes are not shown`);
  if (nJoints > 0 && d.sources.length === 0) notes.push(`no joint torques (${C.TORQUE_PREFIX}<source>[i])`);
  if (nJoints > 0 && !d.joints.some((j) => j.limit)) notes.push(`no ${C.LIMIT_ACTIVE}[i] flags: limits are not shown`);
  if (nJoints > 0 && !d.joints.some((j) => j.broken || j.torqueLimit)) {
    notes.push(`no ${C.BROKEN}[i] flags or torque limits: breaks are not shown`);
  }
  // Topology: profile chains (validated against the joint count) or one plain chain.
  d.parents = new Array(nJoints).fill(-1);
  const chains = profile ? profile.chains : [[1, nJoints]];
  for (const [a, b] of chains) {
    for (let i = a + 1; i <= Math.min(b, nJoints); i += 1) d.parents[i - 1] = i - 2;
  }
  // Leaves in joint order get the tip columns in order.
  const isParent = new Set(d.parents.filter((p) => p >= 0));
  const leaves = [];
  for (let j = 0; j < nJoints; j += 1) if (!isParent.has(j)) leaves.push(j);
  for (const base of C.TIPS) {
    const nt = count(run, (f) => mat(run, base, f, [1, 2, 3]) !== null);
    if (nt > 0) {
      leaves.slice(0, nt).forEach((leaf, f) => d.tips.set(leaf, mat(run, base, f + 1, [1, 2, 3])));
      break;
    }
  }
  // Force groups.
  const missing = [];
  const groups = [...C.FORCE_GROUPS];
  const seen = new Set(groups.flatMap((g) => [g.point, g.vector]));
  for (const c of run.columns) {
    const m = /^([A-Za-z0-9_.]+)_point\[/.exec(c);
    if (m && !seen.has(`${m[1]}${C.GENERIC_FORCE.point}`)) {
      const point = `${m[1]}${C.GENERIC_FORCE.point}`;
      const vector = `${m[1]}${C.GENERIC_FORCE.vector}`;
      seen.add(point);
      groups.push({ label: m[1], point, vector, indexed: c.includes(','), generic: true });
    }
  }
  for (const g of groups) {
    const sign = g.sign || 1;
    if (g.indexed) {
      const n = count(run, (p) => mat(run, g.point, p, [1, 2, 3]) && mat(run, g.vector, p, [1, 2, 3]));
      for (let p = 1; p <= n; p += 1) {
        const label = g.names && g.names[p - 1] ? `${g.label}: ${g.names[p - 1]}` : `${g.label} ${p}`;
        d.forces.push({ label, point: mat(run, g.point, p, [1, 2, 3]), vector: mat(run, g.vector, p, [1, 2, 3]), sign, var: `${g.vector}[${p},*]` });
      }
      if (n === 0 && !g.generic) missing.push(`${g.label} (${g.point}[p,k], ${g.vector}[p,k])`);
    } else {
      const point = vec(run, g.point, [1, 2, 3]);
      const vector = vec(run, g.vector, [1, 2, 3]);
      if (point && vector) d.forces.push({ label: g.label, point, vector, sign, var: `${g.vector}[*]` });
      else if (!g.generic) missing.push(`${g.label} (${g.point}[k], ${g.vector}[k])`);
    }
  }
  d.missingForces = missing;
  return d;
}

/**
 * Safety severity of joint `j` (0-based) at row `i`: 2 broken or torque limit reached,
 * 1 at a range-of-motion limit, 0 fine.
 */
export function severity(run, joint, i) {
  if (joint.broken && run.at(joint.broken, i) > 0.5) return 2;
  if (joint.torqueLimit) {
    const lim = run.at(joint.torqueLimit.limit, i);
    const tau = run.at(joint.torqueLimit.torque, i);
    if (Number.isFinite(lim) && lim > 0 && Math.abs(tau) >= lim) return 2;
  }
  if (joint.limit && run.at(joint.limit, i) > 0.5) return 1;
  return 0;
}

/** Why joint `joint` is red at row i (for the banner). */
export function redReason(run, joint, i) {
  if (joint.broken && run.at(joint.broken, i) > 0.5) return 'broke';
  return 'reached its torque limit';
}

// mesh.js — what the viewer's page (view.js) and its pose worker (posefetch.js) share: the
// reading of a dessin package (/data, /pos) and the smooth normals render uses. Loaded by
// the page as a script and by the worker with importScripts; it defines self.dessinMesh.
'use strict';
self.dessinMesh = (function () {
  // a package: 'DSV1', kind, version, the JSON's length, the JSON, then the arrays it locates
  function parsePackage(buf) {
    const dv = new DataView(buf);
    if (buf.byteLength < 16 || dv.getUint32(0, true) !== 0x31565344) throw new Error('not a dessin package');
    const jl = dv.getUint32(12, true);
    const meta = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 16, jl)));
    return { meta, base: 16 + jl, buf };
  }
  // S: { pos (float32 xyz), tri (uint32, fanned from each face), fdeg (each face's degree) }.
  // Each vertex: the sum of the area vectors (Newell) of the faces round it, as render does,
  // normalised (0 0 1 where they cancel). Into S.nOut (made, or remade when S.nOut is
  // missing, detached or of another length) through S.nAcc, kept from pose to pose.
  function normals(s) {
    const pos = s.pos, tri = s.tri, fdeg = s.fdeg, len = pos.length;
    if (!s.nAcc || s.nAcc.length !== len) s.nAcc = new Float64Array(len);
    if (!s.nOut || s.nOut.length !== len) s.nOut = new Float32Array(len);
    const acc = s.nAcc, n = s.nOut;
    acc.fill(0);
    let t = 0;
    for (let f = 0; f < fdeg.length; f++) {
      const nt = fdeg[f] - 2;
      let nx = 0, ny = 0, nz = 0;
      for (let k = 0; k < nt; k++) {
        const a = 3 * tri[3 * (t + k)], b = 3 * tri[3 * (t + k) + 1], c = 3 * tri[3 * (t + k) + 2];
        const ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
        const vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
        nx += uy * vz - uz * vy; ny += uz * vx - ux * vz; nz += ux * vy - uy * vx;
      }
      // the face's corners: the fan's apex, each triangle's second corner, the last one's third
      let v = 3 * tri[3 * t];
      acc[v] += nx; acc[v + 1] += ny; acc[v + 2] += nz;
      for (let k = 0; k < nt; k++) {
        v = 3 * tri[3 * (t + k) + 1];
        acc[v] += nx; acc[v + 1] += ny; acc[v + 2] += nz;
      }
      if (nt > 0) {
        v = 3 * tri[3 * (t + nt - 1) + 2];
        acc[v] += nx; acc[v + 1] += ny; acc[v + 2] += nz;
      }
      t += nt;
    }
    for (let i = 0; i < len; i += 3) {
      const x = acc[i], y = acc[i + 1], z = acc[i + 2];
      const l = Math.sqrt(x * x + y * y + z * z);   // not Math.hypot: several times slower
      if (l > 0) { n[i] = x / l; n[i + 1] = y / l; n[i + 2] = z / l; }
      else { n[i] = 0; n[i + 1] = 0; n[i + 2] = 1; }
    }
    return n;
  }
  // A coarser triangle list over the same vertices, for the pictures drawn while a slider
  // moves: the vertices are clustered in cubes of side CELL (those of one part only, by PART
  // when given), each cluster drawn at its member nearest the members' mean (an original
  // vertex, so the posed positions and normals serve both lists), each triangle of TRI with
  // its corners in three clusters kept once (vertex clustering). POS gives the places the
  // clusters are made at; the list is made once per model, not per pose.
  function coarse(pos, tri, part, cell) {
    const nv = pos.length / 3, rep = new Int32Array(nv);
    let lo = [Infinity, Infinity, Infinity];
    for (let i = 0; i < pos.length; i += 3) for (let c = 0; c < 3; c++) if (pos[i + c] < lo[c]) lo[c] = pos[i + c];
    const key = (v) => {
      const x = Math.floor((pos[3 * v] - lo[0]) / cell), y = Math.floor((pos[3 * v + 1] - lo[1]) / cell), z = Math.floor((pos[3 * v + 2] - lo[2]) / cell);
      return (part ? part[v] : 0) + ',' + x + ',' + y + ',' + z;
    };
    const clusters = new Map();
    for (let v = 0; v < nv; v++) {
      const k = key(v);
      let c = clusters.get(k);
      if (!c) { c = { sx: 0, sy: 0, sz: 0, n: 0, members: [] }; clusters.set(k, c); }
      c.sx += pos[3 * v]; c.sy += pos[3 * v + 1]; c.sz += pos[3 * v + 2]; c.n++;
      c.members.push(v);
    }
    for (const c of clusters.values()) {
      const mx = c.sx / c.n, my = c.sy / c.n, mz = c.sz / c.n;
      let best = c.members[0], bd = Infinity;
      for (const v of c.members) {
        const dx = pos[3 * v] - mx, dy = pos[3 * v + 1] - my, dz = pos[3 * v + 2] - mz, d = dx * dx + dy * dy + dz * dz;
        if (d < bd) { bd = d; best = v; }
      }
      for (const v of c.members) rep[v] = best;
    }
    const out = new Uint32Array(tri.length), seen = new Set();
    let n = 0;
    for (let t = 0; t < tri.length; t += 3) {
      const a = rep[tri[t]], b = rep[tri[t + 1]], c = rep[tri[t + 2]];
      if (a === b || b === c || a === c) continue;
      const lo3 = Math.min(a, b, c), hi3 = Math.max(a, b, c), k = lo3 + ',' + (a + b + c - lo3 - hi3) + ',' + hi3;
      if (seen.has(k)) continue;
      seen.add(k);
      out[n++] = a; out[n++] = b; out[n++] = c;
    }
    return out.slice(0, n);
  }
  return { parsePackage, normals, coarse };
})();

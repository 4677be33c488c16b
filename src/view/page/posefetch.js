// posefetch.js — the viewer page's worker for poses: told of each pose dessin announces, it
// fetches /pos (one fetch at a time; when several poses were announced meanwhile, only the
// latest is fetched next), computes the surface's normals and hands positions and normals to
// the page (transferred, not copied), so neither the transfer nor the normals hold up the
// page's drawing. Its address carries the page's token.
'use strict';
importScripts('mesh.js' + self.location.search);
const token = new URLSearchParams(self.location.search).get('token');
let solids = [], version = -1, wanted = 0, got = 0, busy = false;

self.onmessage = (ev) => {
  const m = ev.data;
  if (m.kind === 'solids') {
    // the topology of what the page loaded from /data: version V, per solid tri and fdeg
    version = m.v; solids = m.solids; wanted = 0; got = 0;
    // and the coarser triangles drawn while a slider moves (none for a solid without joints)
    const tris = solids.map((s) => (s.tri && s.rest ? self.dessinMesh.coarse(s.rest, s.tri, s.part, m.cell) : null));
    solids.forEach((s) => { s.rest = null; s.part = null; });
    self.postMessage({ kind: 'coarse', v: m.v, cell: m.cell, tris }, tris.filter((t) => t).map((t) => t.buffer));
  } else if (m.kind === 'want') {
    if (m.v > wanted) wanted = m.v;
    pump();
  } else if (m.kind === 'recycle') {
    // the page gives back the normals arrays it has uploaded, for the next pose
    m.nrm.forEach((a, i) => { if (a && solids[i] && a.length === solids[i].nv * 3) solids[i].nOut = a; });
  }
};

async function pump() {
  if (busy) return;
  busy = true;
  try {
    while (wanted > got) {
      const want = wanted;
      const t0 = performance.now();
      const r = await fetch('/pos?token=' + token, { cache: 'no-store' });
      if (!r.ok) throw new Error('/pos: ' + r.status);
      const buf = await r.arrayBuffer();
      const t1 = performance.now();
      const { meta, base } = self.dessinMesh.parsePackage(buf);
      if (meta.base !== version) { self.postMessage({ kind: 'stale', base: meta.base, v: meta.v }); got = want; continue; }
      const nrm = meta.solids.map((m, i) => {
        const s = solids[i];
        if (!s.tri) return null;   // a solid without joints keeps its shape and normals
        s.pos = new Float32Array(buf, base + m.off.pos, 3 * s.nv);
        const n = self.dessinMesh.normals(s);
        s.nOut = null;   // transferred below
        return n;
      });
      got = Math.max(want, meta.v);
      self.postMessage({ kind: 'pose', buf, nrm, fetchMs: t1 - t0, normalsMs: performance.now() - t1, fetch0: t0 + performance.timeOrigin },
                       [buf, ...nrm.filter((n) => n).map((n) => n.buffer)]);
    }
  } catch (e) {
    self.postMessage({ kind: 'error', text: String(e) });
  }
  busy = false;
}

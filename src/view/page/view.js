// view.js — dessin's live viewer page. It draws what (show ...) published, with the camera,
// lights and colours of render (camera.h, raster.c): the Front / Right / Three-quarter
// buttons fit the model exactly as render frames it for this canvas's size. Data comes from
// the program's own server: /data (the whole model), /pos (positions after a pose), /events
// (Server-Sent Events saying what changed); picks and slider moves are POSTs. Every request
// carries the page's token.
'use strict';
(function () {
  const token = document.body.dataset.token;
  const url = (p) => p + (p.indexOf('?') >= 0 ? '&' : '?') + 'token=' + token;
  const $ = (id) => document.getElementById(id);
  const canvas = $('view');
  const statusEl = $('status');
  const bannerEl = $('banner');
  const hoverEl = $('hover');
  const labelsEl = $('labels');
  const jointsEl = $('joints');
  const DEG = Math.PI / 180;
  const MARGIN = 0.05;
  // raster.c's palette and camera.c's default colours (sRGB)
  const PALETTE = [[0.85, 0.68, 0.56], [0.55, 0.70, 0.85], [0.62, 0.80, 0.55], [0.90, 0.80, 0.45],
                   [0.80, 0.55, 0.70], [0.50, 0.78, 0.76], [0.88, 0.58, 0.45], [0.70, 0.65, 0.88]];
  const BASE = [0.82, 0.70, 0.60], LINE = [0.12, 0.12, 0.12], OVERLAY = [0.10, 0.16, 0.45];
  const VIEWS = { front: [0, 0], right: [-90, 0], 'three-quarter': [30, 15] };

  // What tests and the benchmark read.
  const stats = window.__dessin = {
    version: 0, poseVersion: 0, frames: 0, drawnVersion: 0, drawnPose: 0, drawnAt: 0,
    loadedAt: 0, errors: [], lastPick: null, poseSentAt: 0, poseLatency: [], camera: null,
    poseFrames: 0, frameLog: [], lowFrames: 0, lowFrame: false,
  };
  // Where a posed frame's time goes (milliseconds): from the announcement heard to the
  // worker's fetch of /pos, the fetch, the normals (both in the worker), the hand-over to the
  // page, the upload, the wait for the animation frame, the GL calls, the joint labels, the
  // GPU (measured only with stats.sync). The last 200 posed frames, in frameLog.
  let heardAt = 0;

  // no antialiasing of the canvas's own: draw antialiases the still picture in a framebuffer
  const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
  if (!gl) { setBanner('This browser has no WebGL 2: the viewer cannot draw.'); return; }

  const state = {
    meta: null, solids: [], version: 0, poseVersion: 0, banner: '',
    parts: false, overlay: false, wireframe: false,
    az: 0, el: 0, fitted: true, d: 1, target: [0, 0, 0], fov: 30,
    cam: null, dirty: false, box: null, movingUntil: 0,
  };

  function setStatus(text) { if (statusEl.textContent !== text) statusEl.textContent = text; }
  function setBanner(text) {
    state.banner = text || '';
    bannerEl.textContent = state.banner;
    bannerEl.hidden = !state.banner;
  }

  // ----- vectors
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => { const l = Math.hypot(a[0], a[1], a[2]); return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : a; };
  const { parsePackage, normals } = self.dessinMesh;
  const srgbToLinear = (c) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));

  // ----- GL programs
  function compile(type, src) {
    const s = gl.createShader(type);
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error('shader: ' + gl.getShaderInfoLog(s));
    return s;
  }
  function program(vs, fs, attribs) {
    const p = gl.createProgram();
    gl.attachShader(p, compile(gl.VERTEX_SHADER, vs));
    gl.attachShader(p, compile(gl.FRAGMENT_SHADER, fs));
    attribs.forEach((a, i) => gl.bindAttribLocation(p, i, a));
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error('program: ' + gl.getProgramInfoLog(p));
    const u = {};
    const n = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
    for (let i = 0; i < n; i++) { const info = gl.getActiveUniform(p, i); u[info.name] = gl.getUniformLocation(p, info.name); }
    return { p, u };
  }
  let surfProg = null, lineProg = null;

  // ----- the camera of camera.c
  function basis(az, el) {
    const a = az * DEG, e = el * DEG;
    const ca = Math.cos(a), sa = Math.sin(a), ce = Math.cos(e), se = Math.sin(e);
    const back = [-sa * ce, ca * ce, se], up = [sa * se, -ca * se, ce];
    return { back, up, right: cross(up, back) };
  }
  function hasControl() { return state.solids.some((s) => s.cpos !== s.pos); }
  function eachPoint(fn) {
    for (const s of state.solids) {
      for (const arr of s.cpos === s.pos ? [s.pos] : [s.pos, s.cpos]) for (let i = 0; i < arr.length; i += 3) fn(arr[i], arr[i + 1], arr[i + 2]);
    }
  }
  // the box of the points EACH gives (every shown point, or those drawn)
  function bounds(each = eachPoint) {
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    let any = false;
    each((x, y, z) => {
      any = true;
      if (x < lo[0]) lo[0] = x; if (x > hi[0]) hi[0] = x;
      if (y < lo[1]) lo[1] = y; if (y > hi[1]) hi[1] = y;
      if (z < lo[2]) lo[2] = z; if (z > hi[2]) hi[2] = z;
    });
    if (!any) return { lo: [-1, -1, -1], hi: [1, 1, 1], any };
    return { lo, hi, any };
  }
  // camera_fit for a perspective camera with distance 0: the nearest eye that sees every
  // vertex inside the inner frame, then centred and zoomed to fill it.
  // as render frames what it draws: the control polyhedra too only while they are shown
  function eachDrawn(fn) {
    for (const s of state.solids) {
      for (const arr of s.cpos === s.pos || !state.overlay ? [s.pos] : [s.pos, s.cpos]) for (let i = 0; i < arr.length; i += 3) fn(arr[i], arr[i + 1], arr[i + 2]);
    }
  }
  function fitCamera(W, H, az, el, fov) {
    const b = basis(az, el);
    const { lo, hi, any } = bounds(eachDrawn);
    const centre = [0.5 * lo[0] + 0.5 * hi[0], 0.5 * lo[1] + 0.5 * hi[1], 0.5 * lo[2] + 0.5 * hi[2]];
    let radius = 0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    if (!(radius > 0)) radius = 1;
    const inner = 1 - 2 * MARGIN, ty = Math.tan(fov * DEG / 2), tx = ty * W / H;
    let need = 0;
    eachDrawn((x, y, z) => {
      const q = [x - centre[0], y - centre[1], z - centre[2]];
      const a = Math.abs(dot(q, b.right)), c = Math.abs(dot(q, b.up)), cb = dot(q, b.back);
      const n1 = cb + a / (tx * inner), n2 = cb + c / (ty * inner);
      if (n1 > need) need = n1;
      if (n2 > need) need = n2;
      if (cb + 0.05 * radius > need) need = cb + 0.05 * radius;
    });
    const d = need > 0 ? need : radius / Math.sin(fov * DEG / 2);
    const cam = { W, H, ...b, eye: [centre[0] + d * b.back[0], centre[1] + d * b.back[1], centre[2] + d * b.back[2]],
                  focal: (H / 2) / ty, cx: W / 2, cy: H / 2, centre, radius, d };
    if (!any) return cam;
    let umin = Infinity, umax = -Infinity, vmin = Infinity, vmax = -Infinity;
    const e = cam.eye;
    eachDrawn((x, y, z) => {
      const p = [x - e[0], y - e[1], z - e[2]];
      const depth = -dot(p, b.back);
      if (depth > 0) {
        const u = dot(p, b.right) / depth, w = dot(p, b.up) / depth;
        if (u < umin) umin = u; if (u > umax) umax = u;
        if (w < vmin) vmin = w; if (w > vmax) vmax = w;
      }
    });
    if (!(umax >= umin && vmax >= vmin)) return cam;
    let f = Infinity;
    if (umax > umin) f = W * inner / (umax - umin);
    if (vmax > vmin && H * inner / (vmax - vmin) < f) f = H * inner / (vmax - vmin);
    if (f === Infinity) return cam;
    cam.focal = f;
    cam.cx = W / 2 - f * 0.5 * (umin + umax);
    cam.cy = H / 2 + f * 0.5 * (vmin + vmax);
    return cam;
  }
  function orbitCamera(W, H) {
    const b = basis(state.az, state.el);
    const t = state.target, d = state.d;
    const { lo, hi } = state.box;
    const radius = 0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
    return { W, H, ...b, eye: [t[0] + d * b.back[0], t[1] + d * b.back[1], t[2] + d * b.back[2]],
             focal: (H / 2) / Math.tan(state.fov * DEG / 2), cx: W / 2, cy: H / 2,
             centre: [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2], radius, d };
  }
  function camera() {
    const W = canvas.width, H = canvas.height;
    if (!state.box) state.box = bounds();
    const key = [W, H, state.az, state.el, state.fitted, state.overlay, state.d, state.target.join(), state.fov, state.box.lo.join(), state.box.hi.join()].join(';');
    if (state.cam && state.cam.key === key) return state.cam;
    const cam = state.fitted ? fitCamera(W, H, state.az, state.el, 30) : orbitCamera(W, H);
    cam.key = key;
    // the depth range: the framed sphere, from a little in front of the eye
    const dc = dot(sub(cam.centre, cam.eye), cam.back) * -1;
    cam.near = Math.max(dc - 1.5 * cam.radius, 1e-3 * Math.max(dc, cam.radius));
    cam.far = Math.max(dc + 1.5 * cam.radius, cam.near * 2);
    cam.mvp = mvp(cam);
    state.cam = cam;
    stats.camera = { W, H, az: state.az, el: state.el, fitted: state.fitted, focal: cam.focal, cx: cam.cx, cy: cam.cy, eye: cam.eye };
    return cam;
  }
  // world -> (along right, along up, depth), then camera.h's pixels as clip coordinates
  function mvp(c) {
    const r = c.right, u = c.up, b = c.back, e = c.eye;
    const V = [r[0], r[1], r[2], -dot(r, e),
               u[0], u[1], u[2], -dot(u, e),
               -b[0], -b[1], -b[2], dot(b, e),
               0, 0, 0, 1];
    const N = c.near, F = c.far, W = c.W, H = c.H;
    const P = [2 * c.focal / W, 0, 2 * c.cx / W - 1, 0,
               0, 2 * c.focal / H, 1 - 2 * c.cy / H, 0,
               0, 0, (F + N) / (F - N), -2 * F * N / (F - N),
               0, 0, 1, 0];
    const M = new Float32Array(16);   // column-major P * V
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 4; j++) {
        let s = 0;
        for (let k = 0; k < 4; k++) s += P[4 * i + k] * V[4 * k + j];
        M[4 * j + i] = s;
      }
    return M;
  }
  function project(c, p) {
    const q = sub(p, c.eye);
    const depth = -dot(q, c.back);
    if (!(depth > 0)) return null;
    return [c.cx + c.focal * dot(q, c.right) / depth, c.cy - c.focal * dot(q, c.up) / depth];
  }

  // ----- model data
  function colours(s) {
    const c = new Float32Array(s.pos.length);
    const lin = (rgb) => rgb.map(srgbToLinear);
    const base = lin(BASE), pal = PALETTE.map(lin);
    for (let v = 0; v < s.nv; v++) {
      const rgb = state.parts ? pal[s.part[v] % 8] : base;
      c[3 * v] = rgb[0]; c[3 * v + 1] = rgb[1]; c[3 * v + 2] = rgb[2];
    }
    return c;
  }
  function wireEdges(s) {
    // each face's own edges (not the fan's diagonals), once per pair: counted, then written
    const T = s.tri, D = s.fdeg;
    const faceLoop = (t, nt, fn) => {
      const first = T[3 * t];
      let prev = first;
      for (let k = 0; k < nt; k++) { const v = T[3 * (t + k) + 1]; fn(prev, v); prev = v; }
      const last = nt > 0 ? T[3 * (t + nt - 1) + 2] : first;
      fn(prev, last);
      fn(last, first);
    };
    let n = 0, t = 0;
    for (let f = 0; f < D.length; f++) { const nt = D[f] - 2; faceLoop(t, nt, (a, b) => { if (a < b) n++; }); t += nt; }
    const out = new Uint32Array(2 * n);
    let o = 0;
    t = 0;
    for (let f = 0; f < D.length; f++) { const nt = D[f] - 2; faceLoop(t, nt, (a, b) => { if (a < b) { out[o++] = a; out[o++] = b; } }); t += nt; }
    return out;
  }
  function buffer(target, data, usage) {
    const b = gl.createBuffer();
    gl.bindBuffer(target, b);
    gl.bufferData(target, data, usage || gl.STATIC_DRAW);
    return b;
  }
  function freeSolid(s) {
    for (const k of ['gPos', 'gNrm', 'gCol', 'gTri', 'gWire', 'gCpos', 'gCedge', 'gLowTri']) if (s[k]) gl.deleteBuffer(s[k]);
    for (const k of ['vaoSurf', 'vaoWire', 'vaoCtl', 'vaoLow']) if (s[k]) gl.deleteVertexArray(s[k]);
  }
  // A vertex array of 3-float attributes ([buffer, location] pairs) drawn by an index buffer.
  function makeVao(attribs, elements) {
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    attribs.forEach(([b, i]) => {
      gl.bindBuffer(gl.ARRAY_BUFFER, b);
      gl.enableVertexAttribArray(i);
      gl.vertexAttribPointer(i, 3, gl.FLOAT, false, 0, 0);
    });
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, elements);
    return vao;
  }
  function makeVaos(s) {
    s.vaoSurf = makeVao([[s.gPos, 0], [s.gNrm, 1], [s.gCol, 2]], s.gTri);
    s.vaoWire = makeVao([[s.gPos, 0]], s.gWire);
    s.vaoCtl = makeVao([[s.gCpos, 0]], s.gCedge);
    gl.bindVertexArray(null);
  }
  function loadFull(pkg) {
    const tl = performance.now();
    const { meta, base, buf } = pkg;
    for (const s of state.solids) freeSolid(s);
    state.solids = meta.solids.map((m) => {
      const s = Object.assign({}, m);
      s.pos = new Float32Array(buf, base + m.off.pos, 3 * m.nv);
      s.tri = new Uint32Array(buf, base + m.off.tri, 3 * m.ntri);
      s.fdeg = new Uint16Array(buf, base + m.off.fdeg, m.nf);
      s.part = m.off.part >= 0 ? new Uint16Array(buf, base + m.off.part, m.nv) : new Uint16Array(m.nv);
      s.cpos = m.off.cpos >= 0 ? new Float32Array(buf, base + m.off.cpos, 3 * m.cnv) : s.pos;
      s.cedge = m.off.cedge >= 0 ? new Uint32Array(buf, base + m.off.cedge, 2 * m.cne) : null;   // level 0: the wireframe's, when drawn
      s.triFace = new Uint32Array(m.ntri);
      let t = 0;
      for (let f = 0; f < m.nf; f++) for (let k = 0; k < s.fdeg[f] - 2; k++) s.triFace[t++] = f;
      s.gPos = buffer(gl.ARRAY_BUFFER, s.pos, gl.DYNAMIC_DRAW);
      s.gNrm = buffer(gl.ARRAY_BUFFER, normals(s), gl.DYNAMIC_DRAW);
      s.gCol = buffer(gl.ARRAY_BUFFER, colours(s));
      s.gTri = buffer(gl.ELEMENT_ARRAY_BUFFER, s.tri);
      s.wire = null;
      s.gWire = gl.createBuffer();
      s.gCpos = buffer(gl.ARRAY_BUFFER, s.cpos, gl.DYNAMIC_DRAW);
      s.gCedge = s.cedge ? buffer(gl.ELEMENT_ARRAY_BUFFER, s.cedge) : gl.createBuffer();
      makeVaos(s);
      return s;
    });
    state.meta = meta;
    state.version = meta.v;
    state.poseVersion = 0;
    state.coarseCell = 0;
    // the worker gets the topology (and rest places and parts, for the coarse list) of each
    // solid that can be posed, once this model's first picture is drawn (so that the coarse
    // list is not made while it is)
    const topo = state.solids.map((s) => (s.joints.length ? { nv: s.nv, tri: s.tri.slice(), fdeg: s.fdeg.slice(), rest: s.pos.slice(), part: s.part.slice() } : { nv: s.nv }));
    const box = bounds();
    const cell = Math.hypot(box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]) / COARSE_DIV;
    state.topo = { msg: { kind: 'solids', v: meta.v, solids: topo, cell },
                   transfer: topo.flatMap((t) => (t.tri ? [t.tri.buffer, t.fdeg.buffer, t.rest.buffer, t.part.buffer] : [])) };
    state.overlay = !!meta.overlay;
    state.wireframe = !!meta.wireframe;
    $('t-overlay').checked = state.overlay;
    $('t-wire').checked = state.wireframe;
    $('title').textContent = meta.title || (state.solids.map((s) => s.name).join(', ') || 'dessin');
    state.box = bounds();
    state.cam = null;
    buildJoints();
    stats.version = meta.v;
    stats.loadedAt = Date.now();
    stats.loadMs = performance.now() - tl;
    updateStatus();
    redraw();
  }
  // a pose from the worker: the /pos package and each solid's normals, computed there
  function loadPose(pkg, nrm, prof) {
    const { meta, base, buf } = pkg;
    if (meta.base !== state.version) return false;
    meta.solids.forEach((m, i) => {
      const s = state.solids[i];
      s.pos = new Float32Array(buf, base + m.off.pos, 3 * s.nv);
      s.cpos = m.off.cpos >= 0 ? new Float32Array(buf, base + m.off.cpos, 3 * s.cnv) : s.pos;
      s.volume = m.volume;
      s.joints.forEach((j, k) => { j.pivot = m.joints[k].pivot; j.angles = m.joints[k].angles; });
      gl.bindBuffer(gl.ARRAY_BUFFER, s.gPos);
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, s.pos);
      if (nrm[i]) {
        gl.bindBuffer(gl.ARRAY_BUFFER, s.gNrm);
        gl.bufferSubData(gl.ARRAY_BUFFER, 0, nrm[i]);
      }
      gl.bindBuffer(gl.ARRAY_BUFFER, s.gCpos);
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, s.cpos);
    });
    state.poseVersion = meta.v;
    stats.poseVersion = meta.v;
    state.poseArrived = true;
    prof.loaded = performance.now();
    state.poseProf = prof;
    if (posting || posePending.size) moved();   // more of this drag is on its way
    if (state.fitted) { state.box = bounds(); state.cam = null; }
    syncSliders();
    updateStatus();
    redraw();
    return true;
  }
  function updateStatus(extra) {
    const f = state.solids.reduce((a, s) => a + s.nf, 0), v = state.solids.reduce((a, s) => a + s.nv, 0);
    const vol = state.solids.reduce((a, s) => a + s.volume, 0);
    let text = state.solids.length ? `faces ${f}  vertices ${v}  volume ${vol.toPrecision(6)}` : 'nothing shown';
    if (state.solids.some((s) => s.level > 0)) text += `  (level ${state.solids.map((s) => s.level).join(',')}; control: ${state.solids.reduce((a, s) => a + s.cnf, 0)} faces)`;
    if (extra) text += '  |  ' + extra;
    setStatus(text);
  }

  // ----- fetching what the events announce; one fetch at a time, the latest wins: the
  // whole model here, poses by the worker (posefetch.js), told of each one announced
  let fetching = false, wantFull = 0, wantPose = 0;
  const worker = new Worker(url('/posefetch.js'));
  function sendTopology() {
    if (!state.topo) return;
    worker.postMessage(state.topo.msg, state.topo.transfer);
    state.topo = null;
    askPose();
  }
  function askPose() {
    if (state.topo) return;   // the worker is told of poses once it has the model (sendTopology)
    if (wantPose > state.poseVersion && !(wantFull && wantFull !== state.version)) worker.postMessage({ kind: 'want', v: wantPose });
  }
  worker.onmessage = (ev) => {
    const m = ev.data;
    if (m.kind === 'pose') {
      const arrived = performance.now(), fetch0 = m.fetch0 - performance.timeOrigin;
      const prof = { heard: heardAt ? fetch0 - heardAt : 0, fetch: m.fetchMs, normals: m.normalsMs,
                     hand: arrived - fetch0 - m.fetchMs - m.normalsMs };
      heardAt = 0;
      let pkg = null;
      try { pkg = parsePackage(m.buf); } catch (e) { stats.errors.push(String(e)); return; }
      if (loadPose(pkg, m.nrm, prof)) prof.upload = performance.now() - arrived;
      poseIn();
      worker.postMessage({ kind: 'recycle', nrm: m.nrm }, m.nrm.filter((n) => n).map((n) => n.buffer));
    } else if (m.kind === 'coarse') {
      if (m.v !== state.version) return;
      m.tris.forEach((t, i) => {
        const s = state.solids[i];
        if (!t || !s) return;
        s.gLowTri = buffer(gl.ELEMENT_ARRAY_BUFFER, t);
        s.nLowTri = t.length / 3;
        s.vaoLow = makeVao([[s.gPos, 0], [s.gNrm, 1], [s.gCol, 2]], s.gLowTri);
        gl.bindVertexArray(null);
      });
      state.coarseCell = m.cell;
      stats.coarse = state.solids.map((s) => s.nLowTri || 0);
    } else if (m.kind === 'stale') {
      if (m.base > state.version) { wantFull = m.base; wantPose = m.v; pump(); }
    } else if (m.kind === 'error') {
      stats.errors.push(m.text);
      setStatus('fetch failed: ' + m.text);
    }
  };
  worker.onerror = (e) => { stats.errors.push('pose worker: ' + (e.message || 'failed')); };
  async function fetchBin(path) {
    const t0 = performance.now();
    const r = await fetch(url(path), { cache: 'no-store' });
    if (!r.ok) throw new Error(path + ': ' + r.status);
    // read the stream straight into one buffer of the announced length (faster than
    // arrayBuffer() for tens of megabytes)
    const len = +r.headers.get('Content-Length');
    let buf;
    if (len > 0 && r.body && r.body.getReader) {
      const out = new Uint8Array(len);
      const rd = r.body.getReader();
      let n = 0;
      for (;;) {
        const { done, value } = await rd.read();
        if (done) break;
        if (n + value.length > len) throw new Error(path + ': more bytes than announced');
        out.set(value, n);
        n += value.length;
      }
      if (n !== len) throw new Error(path + ': the transfer was cut short');
      buf = out.buffer;
    } else buf = await r.arrayBuffer();
    stats.lastFetch = { path, bytes: buf.byteLength, ms: performance.now() - t0 };
    return parsePackage(buf);
  }
  async function pump() {
    if (fetching) return;
    fetching = true;
    try {
      for (;;) {
        if (wantFull && wantFull !== state.version) {
          const want = wantFull;
          const pkg = await fetchBin('/data');
          loadFull(pkg);
          if (pkg.meta.v === want || pkg.meta.v > want) wantFull = pkg.meta.v;
          continue;
        }
        break;
      }
    } catch (e) {
      stats.errors.push(String(e));
      setStatus('fetch failed: ' + e.message);
    }
    fetching = false;
    askPose();
  }
  function onEvent(ev) {
    let m;
    try { m = JSON.parse(ev.data); } catch (e) { return; }
    if (m.kind === 'full') { wantFull = m.v; wantPose = 0; pump(); }
    else if (m.kind === 'pose') {
      if (!heardAt) heardAt = performance.now();
      if (m.base !== state.version) wantFull = m.base;
      wantPose = m.v;
      if (wantFull && wantFull !== state.version) pump(); else askPose();
    } else if (m.kind === 'banner') setBanner(m.text);
    else if (m.kind === 'picked') {
      stats.lastPick = m;
      if (m.solid < 0) { state.pick = null; updateStatus('no vertex there'); }
      else {
        state.pick = m;
        const s = state.solids[m.solid];
        updateStatus(`picked vertex ${m.vertex} of ${s ? s.name : '?'} at (${m.point.map((x) => +x.toFixed(3)).join(' ')})`);
      }
      redraw();
    } else if (m.kind === 'notice') updateStatus(m.text);
  }

  // ----- joints: labels at the pivots and sliders
  function buildJoints() {
    jointsEl.textContent = '';
    labelsEl.textContent = '';
    let any = false;
    state.solids.forEach((s, si) => {
      s.joints.forEach((j, ji) => {
        any = true;
        const lab = document.createElement('div');
        lab.className = 'jl';
        lab.textContent = j.name;
        labelsEl.appendChild(lab);
        j.label = lab;
        const h = document.createElement('h3');
        h.textContent = (state.solids.length > 1 ? s.name + ': ' : '') + j.name;
        jointsEl.appendChild(h);
        j.sliders = [];
        for (const ax of j.axes) {
          const row = document.createElement('div');
          row.className = 'ax';
          const name = document.createElement('span');
          name.textContent = 'xyz'[ax.axis];
          const input = document.createElement('input');
          input.type = 'range';
          input.min = ax.min; input.max = ax.max; input.step = 0.5;
          input.value = j.angles[ax.axis];
          input.id = `j-${si}-${ji}-${ax.axis}`;
          input.title = `${j.name} about ${'xyz'[ax.axis]}, ${ax.min}..${ax.max} degrees`;
          const val = document.createElement('span');
          val.textContent = (+j.angles[ax.axis]).toFixed(1);
          input.addEventListener('input', () => { moved(); val.textContent = (+input.value).toFixed(1); sendPose(si, ji, ax.axis, +input.value); });
          row.append(name, input, val);
          jointsEl.appendChild(row);
          j.sliders.push({ axis: ax.axis, input, val });
        }
      });
    });
    jointsEl.hidden = !any;
    resize();
  }
  function syncSliders() {
    for (const s of state.solids)
      for (const j of s.joints)
        for (const sl of j.sliders || [])
          if (document.activeElement !== sl.input && !posePending.has(sl.input.id)) {
            // only what changed: a write costs the page a new layout
            const a = j.angles[sl.axis], text = (+a).toFixed(1);
            if (+sl.input.value !== a) sl.input.value = a;
            if (sl.val.textContent !== text) sl.val.textContent = text;
          }
  }
  // one POST in flight; the newest value of each slider goes next
  const posePending = new Map();
  let posting = false;
  function sendPose(si, ji, axis, deg) {
    posePending.set(`j-${si}-${ji}-${axis}`, `${si} ${ji} ${axis} ${deg}`);
    stats.poseSentAt = performance.now();
    stats.poseTarget = { si, ji, axis, deg };
    postNext();
  }
  async function postNext() {
    if (posting || ahead >= AHEAD || !posePending.size) return;
    posting = true;
    const [key, body] = posePending.entries().next().value;
    posePending.delete(key);
    let ok = false;
    try {
      ok = (await fetch(url('/pose'), { method: 'POST', body, headers: { 'Content-Type': 'text/plain' } })).ok;
    } catch (e) { stats.errors.push(String(e)); }
    // at most AHEAD poses asked for and not yet in the page (each counted for POSE_WAIT_MS at
    // the most, in case it makes none): dessin poses no more often than the page takes poses in
    posting = false;
    if (ok) {
      ahead++;
      clearTimeout(postTimer);
      postTimer = setTimeout(() => { ahead = 0; postNext(); }, POSE_WAIT_MS);
    }
    postNext();
  }
  const POSE_WAIT_MS = 250, AHEAD = 1;
  let postTimer = 0, ahead = 0;
  function poseIn() {
    if (ahead > 0) ahead--;
    if (!ahead) { clearTimeout(postTimer); postTimer = 0; }
    postNext();
  }

  // ----- drawing
  function lights(c) {
    const comb = (a, b, k) => norm([a * c.right[0] + b * c.up[0] + k * c.back[0], a * c.right[1] + b * c.up[1] + k * c.back[1], a * c.right[2] + b * c.up[2] + k * c.back[2]]);
    const L1 = comb(-0.50, 0.60, 0.65), L2 = comb(0.65, -0.10, 0.75);
    const H1 = norm([L1[0] + c.back[0], L1[1] + c.back[1], L1[2] + c.back[2]]);
    return { L1, L2, H1 };
  }
  function drawLines(vaoKey, countKey, color, cam) {
    gl.useProgram(lineProg.p);
    gl.uniformMatrix4fv(lineProg.u.uMVP, false, cam.mvp);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    gl.depthMask(false);
    for (const [func, alpha] of [[gl.LEQUAL, 1.0], [gl.GREATER, 0.28]]) {
      gl.depthFunc(func);
      gl.uniform4f(lineProg.u.uColor, color[0], color[1], color[2], alpha);
      for (const s of state.solids) {
        const n = countKey(s);
        if (!n) continue;
        gl.bindVertexArray(s[vaoKey]);
        gl.drawElements(gl.LINES, n, gl.UNSIGNED_INT, 0);
      }
    }
    gl.depthMask(true);
    gl.depthFunc(gl.LESS);
    gl.disable(gl.BLEND);
  }
  // The still picture is drawn at the canvas's full size into a framebuffer of 4 samples a
  // pixel, resolved into the canvas (whose own buffer has no antialiasing). While a slider or
  // the camera moves (and for MOVING_MS after the last move) the canvas has half that size
  // each way, scaled up by the browser, and each frame is drawn straight into it, one sample a
  // pixel, without wireframe, overlay or new label places, from the coarse triangle list while
  // its cells stay under COARSE_PX of those pixels; once the moves stop the still picture is
  // drawn again, the same pixels as without the move. On SwiftShader (WebGL on the CPU) such
  // a frame of the level-2 body costs about a fifth of the still one.
  const MOVING_MS = 200, COARSE_DIV = 200, COARSE_PX = 2.5;
  // the side of the coarse list's cells in the half-size picture's pixels, at the model's centre
  function cellPixels(cam) {
    const depth = -dot(sub(cam.centre, cam.eye), cam.back);
    return depth > 0 ? 0.5 * cam.focal * state.coarseCell / depth : Infinity;
  }
  let msaa = null, settleTimer = 0;
  function moved() { state.movingUntil = performance.now() + MOVING_MS; }
  // the still picture's framebuffer of W x H pixels, null if this WebGL cannot make it (the
  // picture is then drawn into the canvas, without antialiasing)
  function msaaTarget(w, h) {
    let t = msaa;
    if (t && t.w === w && t.h === h) return t.ok ? t : null;
    if (!t) t = msaa = { fbo: gl.createFramebuffer(), color: gl.createRenderbuffer(), depth: gl.createRenderbuffer(),
                         samples: Math.min(4, gl.getParameter(gl.MAX_SAMPLES)) };
    t.w = w; t.h = h;
    const samples = t.samples;
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbo);
    gl.bindRenderbuffer(gl.RENDERBUFFER, t.color);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.RGBA8, w, h);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, t.color);
    gl.bindRenderbuffer(gl.RENDERBUFFER, t.depth);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.DEPTH_COMPONENT24, w, h);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, t.depth);
    t.ok = gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    return t.ok ? t : null;
  }
  // the full picture once the moves have stopped
  function settle() {
    const left = state.movingUntil - performance.now();
    if (left > 0) { settleTimer = setTimeout(settle, left + 1); return; }
    settleTimer = 0;
    if (stats.lowFrame) redraw();
  }
  function draw() {
    const t0 = performance.now();
    state.dirty = false;
    const fast = t0 < state.movingUntil && !!state.solids.length;
    let [W, H] = fullSize();
    if (fast) { W = Math.ceil(W / 2); H = Math.ceil(H / 2); }
    if (canvas.width !== W || canvas.height !== H) { canvas.width = W; canvas.height = H; state.cam = null; }
    const into = fast ? null : msaaTarget(W, H);
    gl.bindFramebuffer(gl.FRAMEBUFFER, into ? into.fbo : null);
    gl.viewport(0, 0, W, H);
    stats.lowFrame = fast;
    gl.clearColor(1, 1, 1, 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    if (!state.solids.length || !surfProg) {
      show(into);
      stats.frames++;
      if (state.topo) setTimeout(sendTopology, 0);
      return;
    }
    const cam = camera();
    const L = lights(cam);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.disable(gl.CULL_FACE);
    gl.enable(gl.POLYGON_OFFSET_FILL);
    gl.polygonOffset(1, 1);
    gl.useProgram(surfProg.p);
    gl.uniformMatrix4fv(surfProg.u.uMVP, false, cam.mvp);
    gl.uniform3fv(surfProg.u.uL1, L.L1);
    gl.uniform3fv(surfProg.u.uL2, L.L2);
    gl.uniform3fv(surfProg.u.uH1, L.H1);
    // a moving picture draws the coarse list while its cells stay under COARSE_PX of its pixels
    const coarse = fast && state.coarseCell && cellPixels(cam) <= COARSE_PX;
    stats.coarseFrame = !!coarse;
    gl.uniform1i(surfProg.u.uTwoSided, coarse ? 0 : 1);
    for (const s of state.solids) {
      const c = coarse && s.vaoLow;
      gl.bindVertexArray(c ? s.vaoLow : s.vaoSurf);
      gl.drawElements(gl.TRIANGLES, 3 * (c ? s.nLowTri : s.ntri), gl.UNSIGNED_INT, 0);
    }
    gl.disable(gl.POLYGON_OFFSET_FILL);
    if (fast) {
      stats.lowFrames++;
      if (!settleTimer) settleTimer = setTimeout(settle, state.movingUntil - t0 + 1);
    }
    if (state.wireframe && !fast) {
      for (const s of state.solids)
        if (!s.wire) {
          s.wire = wireEdges(s);
          gl.bindVertexArray(s.vaoWire);
          gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, s.gWire);
          gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, s.wire, gl.STATIC_DRAW);
        }
      drawLines('vaoWire', (s) => s.wire.length, LINE, cam);
    }
    if (state.overlay && !fast) {
      for (const s of state.solids)
        if (!s.cedge) {
          s.cedge = s.wire || wireEdges(s);
          gl.bindVertexArray(s.vaoCtl);
          gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, s.gCedge);
          gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, s.cedge, gl.STATIC_DRAW);
        }
      drawLines('vaoCtl', (s) => s.cedge.length, OVERLAY, cam);
    }
    gl.bindVertexArray(null);
    show(into);
    const tg = performance.now();
    if (!fast) placeLabels(cam);
    const tl = performance.now();
    if (stats.sync) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));   // wait for the GPU: timing only
    const tp = performance.now();
    stats.frames++;
    stats.drawnVersion = state.version;
    stats.drawnPose = state.poseVersion;
    stats.drawnAt = Date.now();
    stats.drawMs = performance.now() - t0;
    if (state.topo) setTimeout(sendTopology, 0);
    if (state.poseArrived) {
      state.poseArrived = false;
      stats.poseFrames++;
      const p = state.poseProf;
      stats.frameLog.push({ heard: p.heard, fetch: p.fetch, normals: p.normals, hand: p.hand, upload: p.upload,
                            wait: t0 - p.loaded, gl: tg - t0, labels: tl - tg, gpu: tp - tl, at: tp, low: !!fast });
      if (stats.frameLog.length > 200) stats.frameLog.shift();
      if (stats.poseSentAt) stats.poseLatency.push(performance.now() - stats.poseSentAt);
      stats.poseSentAt = 0;
    }
  }
  // the picture drawn into T (antialiased) resolved into the canvas
  function show(t) {
    if (!t) return;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, t.fbo);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    gl.blitFramebuffer(0, 0, t.w, t.h, 0, 0, t.w, t.h, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }
  function placeLabels(cam) {
    const sx = state.client[0] / canvas.width, sy = state.client[1] / canvas.height;
    for (const s of state.solids)
      for (const j of s.joints) {
        const p = project(cam, j.pivot);
        if (!p || !j.label) { if (j.label) j.label.hidden = true; continue; }
        j.label.hidden = false;
        j.label.style.left = (p[0] * sx) + 'px';
        j.label.style.top = (p[1] * sy) + 'px';
      }
    if (state.pick && state.solids[state.pick.solid]) {
      let m = $('pickmark');
      if (!m) { m = document.createElement('div'); m.id = 'pickmark'; m.className = 'jl'; labelsEl.appendChild(m); }
      const p = project(cam, state.pick.point);
      m.textContent = 'vertex ' + state.pick.vertex;
      m.hidden = !p;
      if (p) { m.style.left = (p[0] * sx) + 'px'; m.style.top = (p[1] * sy) + 'px'; m.style.color = '#b3261e'; }
    }
  }
  function redraw() {
    if (state.dirty) return;
    state.dirty = true;
    requestAnimationFrame(draw);
  }
  // the canvas's size is set by draw: its pixels on the screen (this full size), or half as
  // many each way while things move
  function fullSize() {
    if (!state.client) state.client = [canvas.clientWidth, canvas.clientHeight];
    const dpr = window.devicePixelRatio || 1;
    return [Math.max(1, Math.round(state.client[0] * dpr)), Math.max(1, Math.round(state.client[1] * dpr))];
  }
  function resize() {
    state.client = null;   // read again (a layout) by the next draw
    state.cam = null;
    redraw();
  }
  window.addEventListener('resize', resize);
  // (a layout that changed the canvas's size since the last draw read it: not a change that
  // draw itself met, which would cost a second draw)
  if (window.ResizeObserver)
    new ResizeObserver(() => { if (!state.client || state.client[0] !== canvas.clientWidth || state.client[1] !== canvas.clientHeight) resize(); }).observe(canvas);

  // ----- views and interaction
  function setView(name) {
    const v = VIEWS[name];
    state.az = v[0]; state.el = v[1]; state.fitted = true; state.fov = 30;
    state.box = state.solids.length ? bounds() : null;
    state.cam = null;
    redraw();
  }
  function unfit() {
    if (!state.fitted) return;
    const c = camera();
    state.target = c.centre.slice();
    state.d = c.d;
    state.fov = 2 * Math.atan((canvas.height / 2) / c.focal) / DEG;
    state.fitted = false;
  }
  $('b-front').onclick = () => setView('front');
  $('b-right').onclick = () => setView('right');
  $('b-tq').onclick = () => setView('three-quarter');
  $('b-fit').onclick = () => { state.fitted = true; state.fov = 30; state.box = bounds(); state.cam = null; redraw(); };
  $('t-parts').onchange = (e) => {
    state.parts = e.target.checked;
    for (const s of state.solids) { gl.bindBuffer(gl.ARRAY_BUFFER, s.gCol); gl.bufferData(gl.ARRAY_BUFFER, colours(s), gl.STATIC_DRAW); }
    redraw();
  };
  $('t-overlay').onchange = (e) => { state.overlay = e.target.checked; redraw(); };
  $('t-wire').onchange = (e) => { state.wireframe = e.target.checked; redraw(); };

  // where the pointer is, in the pixels of the full-size canvas (whatever size it has now)
  function canvasPixel(ev) {
    const r = canvas.getBoundingClientRect(), [W, H] = fullSize();
    return [(ev.clientX - r.left) * W / r.width, (ev.clientY - r.top) * H / r.height];
  }
  const pointers = new Map();
  let drag = null;
  canvas.addEventListener('pointerdown', (ev) => {
    canvas.setPointerCapture(ev.pointerId);
    pointers.set(ev.pointerId, canvasPixel(ev));
    drag = { start: canvasPixel(ev), moved: false, button: ev.button, shift: ev.shiftKey, multi: pointers.size > 1 };
    if (pointers.size > 1) drag.multi = true;
  });
  canvas.addEventListener('pointermove', (ev) => {
    const p = canvasPixel(ev);
    if (!pointers.has(ev.pointerId)) { hoverAt(p, ev); return; }
    const prev = pointers.get(ev.pointerId);
    pointers.set(ev.pointerId, p);
    if (!drag) return;
    if (Math.hypot(p[0] - drag.start[0], p[1] - drag.start[1]) > 3) drag.moved = true;
    if (!drag.moved || !state.solids.length) return;
    unfit();
    const dx = p[0] - prev[0], dy = p[1] - prev[1];
    if (pointers.size >= 2) {
      // two fingers: pinch zooms, the midpoint pans
      const pts = [...pointers.values()];
      const others = [...pointers.entries()].filter(([id]) => id !== ev.pointerId).map(([, q]) => q);
      const o = others[0];
      const before = Math.hypot(prev[0] - o[0], prev[1] - o[1]), after = Math.hypot(pts[0][0] - pts[1][0], pts[0][1] - pts[1][1]);
      if (before > 0 && after > 0) state.d *= before / after;
      pan(dx / 2, dy / 2);
    } else if (drag.button === 2 || drag.button === 1 || drag.shift) pan(dx, dy);
    else {
      state.az -= dx * 0.4;
      state.el = Math.max(-90, Math.min(90, state.el + dy * 0.4));
    }
    state.cam = null;
    moved();
    redraw();
  });
  function pan(dx, dy) {
    const c = camera();
    const k = state.d / (c.focal * fullSize()[0] / canvas.width);
    for (let i = 0; i < 3; i++) state.target[i] += (-dx * c.right[i] + dy * c.up[i]) * k;
  }
  function endPointer(ev) {
    pointers.delete(ev.pointerId);
    if (drag && !drag.moved && !drag.multi && ev.type === 'pointerup' && drag.button === 0 && !pointers.size) pick(canvasPixel(ev));
    if (!pointers.size) drag = null;
  }
  canvas.addEventListener('pointerup', endPointer);
  canvas.addEventListener('pointercancel', endPointer);
  canvas.addEventListener('contextmenu', (ev) => ev.preventDefault());
  canvas.addEventListener('wheel', (ev) => {
    ev.preventDefault();
    if (!state.solids.length) return;
    unfit();
    state.d *= Math.exp(ev.deltaY * 0.0015);
    state.cam = null;
    moved();
    redraw();
  }, { passive: false });
  canvas.addEventListener('pointerleave', () => { hoverEl.hidden = true; });

  // A click asks dessin for the control vertex that pick gives for this pixel and camera.
  function pick(p) {
    if (!state.solids.length) return;
    const x = Math.floor(p[0]), y = Math.floor(p[1]);
    const t = state.target;
    const [W, H] = fullSize();
    const body = [x, y, W, H, state.fitted ? (state.overlay || !hasControl() ? 1 : 2) : 0, state.az, state.el,
                  state.fitted ? 0 : state.d, state.fitted ? 30 : state.fov, t[0], t[1], t[2]].join(' ');
    stats.pickSent = { x, y, W, H, fitted: state.fitted };
    fetch(url('/pick'), { method: 'POST', body, headers: { 'Content-Type': 'text/plain' } })
      .catch((e) => stats.errors.push(String(e)));
  }

  // Hover: the triangle under the pointer, by a ray through the pixel centre.
  let hoverTimer = 0;
  function hoverAt(p, ev) {
    if (hoverTimer) return;
    hoverTimer = setTimeout(() => {
      hoverTimer = 0;
      const [W, H] = fullSize();
      const hit = rayHit([p[0] * canvas.width / W, p[1] * canvas.height / H]);
      if (!hit) { hoverEl.hidden = true; return; }
      const s = state.solids[hit.solid];
      const part = s.parts[s.part[s.tri[3 * hit.tri]]] || 'part ' + s.part[s.tri[3 * hit.tri]];
      hoverEl.textContent = `${s.name}: ${part}, face ${s.triFace[hit.tri]}`;
      const r = canvas.getBoundingClientRect();
      hoverEl.style.left = (ev.clientX - r.left + 12) + 'px';
      hoverEl.style.top = (ev.clientY - r.top + 12) + 'px';
      hoverEl.hidden = false;
    }, 60);
  }
  function rayHit(p) {
    if (!state.solids.length) return null;
    const c = camera();
    const u = (p[0] + 0 - c.cx) / c.focal, v = -(p[1] - c.cy) / c.focal;
    const dir = [u * c.right[0] + v * c.up[0] - c.back[0], u * c.right[1] + v * c.up[1] - c.back[1], u * c.right[2] + v * c.up[2] - c.back[2]];
    const o = c.eye;
    let best = Infinity, hit = null;
    state.solids.forEach((s, si) => {
      const P = s.pos, T = s.tri;
      for (let t = 0; t < s.ntri; t++) {
        const a = 3 * T[3 * t], b = 3 * T[3 * t + 1], cc = 3 * T[3 * t + 2];
        const e1x = P[b] - P[a], e1y = P[b + 1] - P[a + 1], e1z = P[b + 2] - P[a + 2];
        const e2x = P[cc] - P[a], e2y = P[cc + 1] - P[a + 1], e2z = P[cc + 2] - P[a + 2];
        const px = dir[1] * e2z - dir[2] * e2y, py = dir[2] * e2x - dir[0] * e2z, pz = dir[0] * e2y - dir[1] * e2x;
        const det = e1x * px + e1y * py + e1z * pz;
        if (det > -1e-12 && det < 1e-12) continue;
        const inv = 1 / det;
        const tx = o[0] - P[a], tyy = o[1] - P[a + 1], tz = o[2] - P[a + 2];
        const uu = (tx * px + tyy * py + tz * pz) * inv;
        if (uu < 0 || uu > 1) continue;
        const qx = tyy * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - tyy * e1x;
        const vv = (dir[0] * qx + dir[1] * qy + dir[2] * qz) * inv;
        if (vv < 0 || uu + vv > 1) continue;
        const dist = (e2x * qx + e2y * qy + e2z * qz) * inv;
        if (dist > 0 && dist < best) { best = dist; hit = { solid: si, tri: t }; }
      }
    });
    return hit;
  }

  // Test hook: what the canvas shows, from the drawing buffer (kept between frames).
  stats.pixels = function () {
    const W = canvas.width, H = canvas.height;
    const px = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let n = 0, sum = 0;
    for (let i = 0; i < px.length; i += 4) {
      if (px[i] < 250 || px[i + 1] < 250 || px[i + 2] < 250) { n++; sum = (sum * 31 + px[i] + 7 * px[i + 1] + 13 * px[i + 2] + i) % 1000000007; }
    }
    return { W, H, covered: n, hash: sum };
  };
  // the picture as rows top to bottom: '1' where the surface is drawn, and the mean colour there
  stats.mask = function () {
    const W = canvas.width, H = canvas.height;
    const px = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const rows = [];
    const sum = [0, 0, 0];
    let n = 0;
    for (let y = H - 1; y >= 0; y--) {
      let row = '';
      for (let x = 0; x < W; x++) {
        const i = 4 * (y * W + x);
        const on = px[i] < 250 || px[i + 1] < 250 || px[i + 2] < 250;
        row += on ? '1' : '0';
        if (on) { sum[0] += px[i]; sum[1] += px[i + 1]; sum[2] += px[i + 2]; n++; }
      }
      rows.push(row);
    }
    return { W, H, rows, mean: sum.map((v) => v / Math.max(n, 1)) };
  };
  stats.pixel = function (x, y) {
    const px = new Uint8Array(4);
    gl.readPixels(x, canvas.height - 1 - y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return [px[0], px[1], px[2]];
  };
  stats.hover = (x, y) => rayHit([x, y]);
  stats.view = () => ({ az: state.az, el: state.el, d: state.d, fov: state.fov, target: state.target, fitted: state.fitted });
  stats.state = () => ({ version: state.version, poseVersion: state.poseVersion, fitted: state.fitted, solids: state.solids.map((s) => ({ name: s.name, nv: s.nv, nf: s.nf, ntri: s.ntri, joints: s.joints.map((j) => ({ name: j.name, angles: j.angles, axes: j.axes })) })), banner: state.banner });

  // ----- start: the shaders, then the event stream
  Promise.all(['surface.vert', 'surface.frag', 'line.vert', 'line.frag'].map((n) => fetch(url('/' + n)).then((r) => {
    if (!r.ok) throw new Error(n + ': ' + r.status);
    return r.text();
  }))).then(([sv, sf, lv, lf]) => {
    surfProg = program(sv, sf, ['aPos', 'aNrm', 'aCol']);
    lineProg = program(lv, lf, ['aPos']);
    const es = new EventSource(url('/events'));
    es.onmessage = onEvent;
    es.onerror = () => setStatus('the connection to dessin is closed (it retries)');
    es.onopen = () => { if (!state.solids.length) setStatus('connected; waiting for (show solid)'); };
    resize();
  }).catch((e) => { stats.errors.push(String(e)); setBanner('viewer: ' + e.message); });
  window.addEventListener('error', (e) => stats.errors.push(String(e.message)));
})();

"""browser_test.py DESSIN -- the viewer's page in headless Chromium: it loads with no console
error, its canvas shows the shown solid, a second show changes it, a click picks the vertex
that PICK gives for that pixel, and a slider poses the joint in dessin."""
import os, re, sys, time
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vlib import Dessin, Browser, Report

exe = os.path.abspath(sys.argv[1])
rep = Report()
# make-arm's joints: shoulder, elbow and wrist, and the hand's fingers and thumb
ARM_JOINTS = (['right-shoulder', 'right-elbow', 'right-wrist']
              + ['right-%s-%s' % (f, j) for f in ('index', 'middle', 'ring', 'little')
                 for j in ('mcp', 'pip', 'dip')]
              + ['right-thumb-cmc', 'right-thumb-mcp', 'right-thumb-ip'])
if not Browser.find():
    print('SKIP view browser tests: chromium is not installed (apt-get install -y chromium)')
    sys.exit(0)

d = Dessin(exe)
b = None
try:
    d.eval('(require "body")')
    d.eval('(defparameter *a* (make-arm))')
    d.send('(show *a* :level 1)')
    url = d.viewer_url()
    rep.check('show prints the viewer address on stderr', url is not None, d.err.decode()[-300:])
    b = Browser(url)
    ok = b.wait_js('window.__dessin && window.__dessin.drawnVersion === 1', 60)
    rep.check('the page draws the first show', ok, str(b.js('window.__dessin && window.__dessin.errors')))
    px1 = b.js('window.__dessin.pixels()')
    W, H = px1['W'], px1['H']
    rep.check('the canvas shows the solid (pixels covered)', px1['covered'] > 0.01 * W * H, str(px1))
    # the centre of the drawn solid is skin-coloured, shaded
    cx, cy = b.js('''(() => { const s = window.__dessin.camera; return [s.W, s.H]; })()''')
    rep.check('page camera has the canvas size', cx == W and cy == H, '%s %s' % ((cx, cy), (W, H)))

    # hovering names the part and face under the pointer; each joint's name stands at its pivot
    r = b.js('(() => { const r = document.getElementById("view").getBoundingClientRect(); return [r.left, r.top]; })()')
    spot = b.js('''(() => { const D = window.__dessin, W = D.camera.W, H = D.camera.H;
        for (let x = Math.floor(W * 0.5); x < W; x += 3) if (D.hover(x, Math.floor(H / 2))) return [x, Math.floor(H / 2)];
        return null; })()''')
    if spot:
        b.call('Input.dispatchMouseEvent', type='mouseMoved', x=r[0] + spot[0] + 0.5, y=r[1] + spot[1] + 0.5)
        ok = b.wait_js('!document.getElementById("hover").hidden', 5)
        text = b.js('document.getElementById("hover").textContent')
        parts = d.eval('(format t "~{~a~^ ~}" (solid-parts *a*))').split()
        rep.check('hovering names the part and face', ok and re.search(r': (%s), face \d+$' % '|'.join(map(re.escape, parts)), text or ''),
                  '%s %s' % (text, parts))
    else:
        rep.check('hovering names the part and face', False, 'no surface on the middle row')
    labels = b.js('[...document.querySelectorAll(".jl")].filter((e) => !e.hidden && e.id !== "pickmark").map((e) => e.textContent)')
    rep.check('each joint is named at its pivot', sorted(labels) == sorted(ARM_JOINTS), str(labels))

    # the page's Front view is render's: the same silhouette and about the same colours
    b.js('document.getElementById("t-overlay").click()')   # render draws no overlay here
    b.wait_js('window.__dessin.frames > 0 && document.getElementById("t-overlay").checked === false', 5)
    time.sleep(0.5)
    mask = b.js('window.__dessin.mask()')
    ppm = os.path.join(os.environ.get('TMPDIR', '/tmp'), 'dessin-view-%d.ppm' % os.getpid())
    d.eval('(render (subdivide *a* 1) "%s" :width %d :height %d :view :front)' % (ppm, W, H))
    with open(ppm, 'rb') as f: data = f.read()
    os.unlink(ppm)
    hdr = re.match(rb'P6\s+(\d+)\s+(\d+)\s+255\s', data)
    pix = data[hdr.end():]
    both = either = rcount = 0
    msum = [0, 0, 0]
    for y in range(H):
        row = mask['rows'][y]
        for x in range(W):
            i = 3 * (y * W + x)
            r_on = pix[i] < 250 or pix[i + 1] < 250 or pix[i + 2] < 250
            p_on = row[x] == '1'
            if r_on and p_on: both += 1
            if r_on or p_on: either += 1
            if r_on:
                rcount += 1
                for k in range(3): msum[k] += pix[i + k]
    rn = sum(r.count('1') for r in mask['rows'])
    iou = both / max(either, 1)
    rep.check('the Front view draws the silhouette render draws (overlap > 95 %)', iou > 0.95, 'overlap %.3f' % iou)
    rmean = [v / max(rcount, 1) for v in msum]
    rep.check('the page shades with render\'s lights and colours (mean within 10 levels)',
              all(abs(a - c) < 10 for a, c in zip(rmean, mask['mean'])), '%s %s' % (rmean, mask['mean']))

    # a second show changes what the page draws
    d.eval('(defparameter *b* (make-arm))')
    d.eval('(rotate-joint *b* "right-elbow" :y -60)')
    d.send('(show *b* :level 2)')
    ok = b.wait_js('window.__dessin.drawnVersion === 2', 60)
    px2 = b.js('window.__dessin.pixels()')
    rep.check('a second show is drawn', ok and px2['hash'] != px1['hash'] and px2['covered'] != px1['covered'],
              '%s %s' % (px1, px2))

    # a click picks the vertex PICK gives for the pixel
    found = b.js('''(() => {
        const D = window.__dessin, W = D.camera.W, H = D.camera.H;
        let best = null;
        for (let y = Math.floor(H * 0.3); y < H * 0.7; y += 7)
          for (let x = Math.floor(W * 0.3); x < W * 0.7; x += 7) {
            const p = D.pixel(x, y);
            if (p[0] < 240 && (!best || Math.abs(x - W * 0.45) + Math.abs(y - H * 0.5) < best.d))
              best = { x, y, d: Math.abs(x - W * 0.45) + Math.abs(y - H * 0.5) };
          }
        const r = document.getElementById('view').getBoundingClientRect();
        return best && { x: best.x, y: best.y, cx: r.left + (best.x + 0.5) * r.width / W, cy: r.top + (best.y + 0.5) * r.height / H };
    })()''')
    rep.check('a surface pixel to click', found is not None, 'no covered pixel near the middle')
    if found:
        start = len(d.out)
        d.send('(view-wait 8)')
        time.sleep(0.3)
        b.click(found['cx'], found['cy'])
        m = d.wait_for(r'picked: vertex (\d+) of (\S+) at \(([^)]*)\)', 15, start=start)
        rep.check('a click prints "picked: vertex N of NAME at (x y z)"', m is not None, d.out[start:].decode()[-300:])
        if m:
            got = int(m.group(1))
            d.wait_for(r'NIL\n', 15, start=start)
            want = d.eval('(print (pick *b* %d %d :width %d :height %d))' % (found['x'], found['y'], W, H)).split()
            rep.check('the page picks the vertex pick gives for that pixel', want and want[0] == str(got),
                      'page %d, pick %s at %s' % (got, want, found))
            p = d.eval('(print (list (eq (first *picked*) *b*) (second *picked*) (third *picked*) (nth %d (solid-vertices *b*))))' % got)
            mm = re.search(r'\(T (\d+) (\([^()]*\)) (\([^()]*\))\)', ' '.join((p or '').split()))
            rep.check('*picked* holds (solid index point)', mm and mm.group(1) == str(got) and mm.group(2) == mm.group(3), p)
            ev = b.wait_js('window.__dessin.lastPick && window.__dessin.lastPick.vertex', 5)
            rep.check('the page hears of the pick', ev == got, str(ev))

    # after an orbit and a zoom, a click still picks what PICK gives with the page's camera
    if found:
        r = b.js('(() => { const r = document.getElementById("view").getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()')
        x0, y0 = r[0] + r[2] * 0.5, r[1] + r[3] * 0.5
        b.call('Input.dispatchMouseEvent', type='mousePressed', x=x0, y=y0, button='left', buttons=1, clickCount=1)
        for k in range(1, 11):
            b.call('Input.dispatchMouseEvent', type='mouseMoved', x=x0 + 4 * k, y=y0 + 2 * k, button='left', buttons=1)
        b.call('Input.dispatchMouseEvent', type='mouseReleased', x=x0 + 40, y=y0 + 20, button='left', buttons=0, clickCount=1)
        b.call('Input.dispatchMouseEvent', type='mouseWheel', x=x0, y=y0, deltaX=0, deltaY=-200)
        time.sleep(0.5)
        rep.check('after an orbit the still picture is drawn at full size again',
                  b.wait_js('!window.__dessin.lowFrame && window.__dessin.camera.W === %d' % W, 10, 0.02), str(b.js('window.__dessin.camera')))
        view = b.js('window.__dessin.view()')
        rep.check('dragging orbits the camera', not view['fitted'] and abs(view['az']) > 1 and abs(view['el']) > 1, str(view))
        hit = b.js('''(() => {
            const D = window.__dessin, W = D.camera.W, H = D.camera.H;
            for (let y = Math.floor(H * 0.35); y < H * 0.65; y += 5)
              for (let x = Math.floor(W * 0.35); x < W * 0.65; x += 5)
                if (D.pixel(x, y)[0] < 240) {
                  const r = document.getElementById("view").getBoundingClientRect();
                  return { x, y, cx: r.left + (x + 0.5) * r.width / W, cy: r.top + (y + 0.5) * r.height / H };
                }
            return null; })()''')
        if hit:
            start = len(d.out)
            d.send('(view-wait 6)')
            time.sleep(0.3)
            b.click(hit['cx'], hit['cy'])
            m = d.wait_for(r'picked: vertex (\d+) of', 15, start=start)
            d.wait_for(r'NIL\n', 15, start=start)
            t = view['target']
            form = ('(let* ((bb (solid-bounds *b*)) (lo (first bb)) (hi (second bb)) (tg (list %r %r %r))'
                    ' (h (mapcar (lambda (a b) (/ (- b a) 2)) lo hi)))'
                    ' (print (pick *b* %d %d :width %d :height %d :azimuth %r :elevation %r :distance %r :fov %r'
                    ' :frame (list (mapcar #\'- tg h) (mapcar #\'+ tg h)))))') % (
                        t[0], t[1], t[2], hit['x'], hit['y'], W, H, view['az'], view['el'], view['d'], view['fov'])
            want = d.eval(form)
            rep.check('an orbited page picks what PICK gives for its camera', m and want and want.split()[0] == m.group(1).decode(),
                      '%s %s' % (m and m.group(1), want))

    # touch: one finger orbits, two fingers pinch to zoom and pan
    b.js('document.getElementById("b-front").click()')
    b.call('Emulation.setTouchEmulationEnabled', enabled=True, maxTouchPoints=2)
    r = b.js('(() => { const r = document.getElementById("view").getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2]; })()')
    b.call('Input.dispatchTouchEvent', type='touchStart', touchPoints=[{'x': r[0], 'y': r[1], 'id': 1}])
    for k in range(1, 9):
        b.call('Input.dispatchTouchEvent', type='touchMove', touchPoints=[{'x': r[0] + 5 * k, 'y': r[1], 'id': 1}])
    b.call('Input.dispatchTouchEvent', type='touchEnd', touchPoints=[])
    time.sleep(0.3)
    v1 = b.js('window.__dessin.view()')
    rep.check('a one-finger drag orbits', not v1['fitted'] and v1['az'] < -5 and abs(v1['el']) < 1e-9, str(v1))
    b.call('Input.dispatchTouchEvent', type='touchStart', touchPoints=[{'x': r[0] - 20, 'y': r[1], 'id': 1}, {'x': r[0] + 20, 'y': r[1], 'id': 2}])
    for k in range(1, 9):
        b.call('Input.dispatchTouchEvent', type='touchMove', touchPoints=[{'x': r[0] - 20 - 6 * k, 'y': r[1] + 3 * k, 'id': 1},
                                                                        {'x': r[0] + 20 + 6 * k, 'y': r[1] + 3 * k, 'id': 2}])
    b.call('Input.dispatchTouchEvent', type='touchEnd', touchPoints=[])
    time.sleep(0.3)
    v2 = b.js('window.__dessin.view()')
    rep.check('a pinch zooms in and the fingers pan', v2['d'] < 0.8 * v1['d'] and v2['target'] != v1['target'] and abs(v2['az'] - v1['az']) < 1e-9,
              '%s %s' % (v1, v2))
    b.call('Emulation.setTouchEmulationEnabled', enabled=False)
    b.js('document.getElementById("b-front").click()')

    # a slider poses the joint in dessin
    st = b.js('window.__dessin.state()')
    joints = st['solids'][0]['joints']
    ji = [i for i, j in enumerate(joints) if j['name'] == 'right-elbow']
    rep.check('the page lists the joints with their axes', ji and len(joints) == len(ARM_JOINTS) and joints[ji[0]]['axes'], str(joints))
    if ji:
        ji = ji[0]
        ax = joints[ji]['axes'][0]
        target = round((ax['min'] + 0.3 * (ax['max'] - ax['min'])) * 2) / 2
        before = b.js('window.__dessin.pixels()')
        start = len(d.out)
        d.send('(view-wait 4)')
        time.sleep(0.3)
        b.js('''(() => { const el = document.getElementById("j-0-%d-%d"); el.value = %s;
                 el.dispatchEvent(new Event("input")); return el.value; })()''' % (ji, ax['axis'], target))
        ok = b.wait_js('window.__dessin.poseVersion >= 1 && window.__dessin.drawnPose >= 1', 15)
        after = b.js('window.__dessin.pixels()')
        rep.check('a slider move redraws the posed solid', ok and after['hash'] != before['hash'], '%s %s' % (before, after))
        d.wait_for(r'NIL\n', 15, start=start)
        a = d.eval('(print (joint-angle *b* "right-elbow" :%s))' % 'xyz'[ax['axis']])
        rep.check('joint-angle reads the pose made in the page', a and abs(float(a.split()[0]) - target) < 1e-9,
                  'wanted %s, got %s' % (target, a))
        # a drag: input events every 10 ms for a second and a half; moving frames are drawn at
        # half size from the coarse list, and the picture after the drag is the full-size one,
        # the very pixels a fresh draw gives
        ntri = b.js('window.__dessin.state().solids[0].ntri')
        coarse = b.wait_js('window.__dessin.coarse', 10)
        rep.check('the coarse list for moving frames is made, smaller than the surface',
                  coarse and 0 < coarse[0] < ntri, '%s of %s triangles' % (coarse, ntri))
        start = len(d.out)
        d.send('(view-wait 8)')
        time.sleep(0.3)
        l0 = b.js('window.__dessin.lowFrames')
        last = round((ax['min'] + 0.6 * (ax['max'] - ax['min'])) * 2) / 2
        b.js('''(() => { const el = document.getElementById("j-0-%d-%d"), t0 = performance.now(); let k = 0; window.__dragDone = 0;
                 window.__sizes = [];
                 const t = setInterval(() => {
                   const end = performance.now() - t0 >= 1500;
                   el.value = end ? %s : %s + (%s) * (k++ %% 20) / 20; el.dispatchEvent(new Event("input"));
                   window.__sizes.push(document.getElementById("view").width);
                   if (end) { clearInterval(t); window.__dragDone = 1; } }, 10); })()'''
             % (ji, ax['axis'], last, ax['min'], 0.5 * (ax['max'] - ax['min'])))
        b.wait_js('window.__dragDone', 15, 0.05)
        sizes = b.js('window.__sizes')
        settled = b.wait_js('window.__dessin.drawnPose === window.__dessin.poseVersion && !window.__dessin.lowFrame', 15, 0.02)
        low = b.js('window.__dessin.lowFrames') - l0
        rep.check('a drag draws moving frames at half the canvas\'s size', low > 0 and min(sizes) == (W + 1) // 2,
                  '%d low frames, canvas widths %s, full %d' % (low, sorted(set(sizes)), W))
        still = b.js('window.__dessin.pixels()')
        rep.check('after the drag the canvas is at full size and shows the solid',
                  settled and still['W'] == W and still['H'] == H and still['covered'] > 0.01 * W * H, '%s %s' % (still, (W, H)))
        f = b.js('window.__dessin.frames')
        b.js('window.dispatchEvent(new Event("resize"))')
        b.wait_js('window.__dessin.frames > %d' % f, 10, 0.02)
        fresh = b.js('window.__dessin.pixels()')
        rep.check('the picture after the drag is the one a fresh full draw makes', fresh == still, '%s %s' % (still, fresh))
        d.wait_for(r'NIL\n', 15, start=start)
        a = d.eval('(print (joint-angle *b* "right-elbow" :%s))' % 'xyz'[ax['axis']])
        rep.check('the drag leaves the joint at the slider\'s last angle', a and abs(float(a.split()[0]) - last) < 1e-9,
                  'wanted %s, got %s' % (last, a))
        if os.environ.get('VIEW_SCREENSHOT'):
            b.js('document.getElementById("t-parts").click()')
            time.sleep(0.5)
            b.screenshot(os.environ['VIEW_SCREENSHOT'])
    rep.check('no console error on the page', not b.console_errors and not b.js('window.__dessin.errors.length'),
              str(b.console_errors) + str(b.js('window.__dessin.errors')))
finally:
    if b: b.close()
    d.close()
sys.exit(1 if rep.failed else 0)

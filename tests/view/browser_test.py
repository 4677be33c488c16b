"""browser_test.py DESSIN -- the viewer's page in headless Chromium: it loads with no console
error, its canvas shows the shown solid, a second show changes it, a click picks the vertex
that PICK gives for that pixel, and a slider poses the joint in dessin."""
import os, re, sys, time
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vlib import Dessin, Browser, Report

exe = os.path.abspath(sys.argv[1])
rep = Report()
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

    # a slider poses the joint in dessin
    st = b.js('window.__dessin.state()')
    joints = st['solids'][0]['joints']
    ji = [i for i, j in enumerate(joints) if j['name'] == 'right-elbow']
    rep.check('the page lists the joints with their axes', ji and len(joints) == 3 and joints[ji[0]]['axes'], str(joints))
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

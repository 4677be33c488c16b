"""view_bench.py DESSIN -- the live viewer's figures, in headless Chromium on SwiftShader:
the time from (show body :level 3) to the page having drawn it, from a slider move to the
redraw of the body at level 2 (and the updates a second that gives), and the time a
1,000,000-face mesh takes to reach the page over loopback."""
import os, re, socket, statistics, sys, time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'view'))
from vlib import Dessin, Browser

exe = os.path.abspath(sys.argv[1])
if not Browser.find():
    print('view: SKIP (chromium is not installed: apt-get install -y chromium)')
    sys.exit(0)
d = Dessin(exe)
b = None
status = 0
try:
    d.eval('(require "body")')
    d.eval('(defparameter *b* (make-body))')
    d.eval('(defparameter *p* (skin (list (regular-plate 4 1) (translate (regular-plate 4 1) 0 0 1))))')
    d.send('(show *p*)')
    url = d.viewer_url()
    b = Browser(url, 1000, 800)
    b.wait_js('window.__dessin && window.__dessin.drawnVersion === 1', 60)
    b.js('window.__dessin.sync = true')   # each draw waits for the GPU, so times are of pictures made

    # show of the level-3 body to drawn
    times = []
    for k in range(3):
        v = b.js('window.__dessin.drawnVersion')
        t0 = time.time()
        d.send('(show *b* :level 3)')
        b.wait_js('window.__dessin.drawnVersion === %d' % (v + 1), 120, 0.01)
        drawn = b.js('window.__dessin.drawnAt') / 1000.0
        times.append(drawn - t0)
    faces = b.js('window.__dessin.state().solids[0].nf')
    f = b.js('window.__dessin.lastFetch')
    print('view: show of the level-3 body (%d faces) to drawn: %.3f s (median of 3; package %.1f MB fetched in %.0f ms, one draw %.0f ms)'
          % (faces, statistics.median(times), f['bytes'] / 1e6, f['ms'], b.js('window.__dessin.drawMs')))

    # slider moves at level 2
    v = b.js('window.__dessin.drawnVersion')
    d.send('(show *b* :level 2)')
    b.wait_js('window.__dessin.drawnVersion === %d' % (v + 1), 120, 0.01)
    st = b.js('window.__dessin.state()')
    joints = st['solids'][0]['joints']
    ji = [i for i, j in enumerate(joints) if j['name'] == 'left-elbow' or j['name'] == 'right-elbow'][0]
    ax = joints[ji]['axes'][0]
    d.send('(view-wait 120)')
    time.sleep(0.5)
    lat = []
    n = 30
    t_start = time.time()
    for k in range(n):
        deg = ax['min'] + (ax['max'] - ax['min']) * (0.2 + 0.6 * (k % 10) / 10.0)
        pv = b.js('window.__dessin.drawnPose')
        b.js('(() => { const el = document.getElementById("j-0-%d-%d"); el.value = %f; el.dispatchEvent(new Event("input")); })()'
             % (ji, ax['axis'], deg))
        b.wait_js('window.__dessin.drawnPose > %d' % pv, 30, 0.002)
    total = time.time() - t_start
    lat = b.js('window.__dessin.poseLatency')
    print('view: slider move to redraw, body at level 2 (%d faces): median %.0f ms in the page, %.1f moves/s one after another'
          % (b.js('window.__dessin.state().solids[0].nf'), statistics.median(lat[-n:]), n / total))
    # a drag: input events every 10 ms for 3 s by the clock; how many distinct poses the page
    # draws in that time (and until the last one is drawn), where a posed frame's time goes,
    # and that the still picture after it is at the canvas's full size
    b.wait_js('!window.__dessin.lowFrame', 10, 0.02)
    full = b.js('[document.getElementById("view").width, document.getElementById("view").height]')
    f0, p0, l0 = b.js('[window.__dessin.poseFrames, window.__dessin.drawnPose, window.__dessin.lowFrames || 0]')
    b.js('''(() => { const el = document.getElementById("j-0-%d-%d"), t0 = performance.now(); let k = 0; window.__dragDone = 0;
             const t = setInterval(() => { el.value = %f + (%f) * (k++ %% 50) / 50; el.dispatchEvent(new Event("input"));
                                           if (performance.now() - t0 >= 3000) { clearInterval(t); window.__dragDone = k; } }, 10); })()'''
         % (ji, ax['axis'], ax['min'] + 0.2 * (ax['max'] - ax['min']), 0.6 * (ax['max'] - ax['min'])))
    t0 = time.time()
    time.sleep(3.0)
    b.wait_js('window.__dragDone', 10, 0.01)
    time.sleep(0.05)   # the last POST
    b.wait_js('window.__dessin.drawnPose === window.__dessin.poseVersion', 10, 0.01)
    el = time.time() - t0
    f1, p1, l1, inputs = b.js('[window.__dessin.poseFrames, window.__dessin.drawnPose, window.__dessin.lowFrames || 0, window.__dragDone]')
    log = (b.js('window.__dessin.frameLog') or [])[-(f1 - f0):] if f1 and f1 > f0 else []
    print('view: dragging a slider, body at level 2: %.1f poses drawn a second in the page (SwiftShader; %d of %d drawn at half size;'
          ' %.1f pose versions a second reached; %d input events)' % ((f1 - f0) / el, l1 - l0, f1 - f0, (p1 - p0) / el, inputs))
    if log:
        keys = ('fetch', 'normals', 'hand', 'upload', 'wait', 'gl', 'gpu')
        print('view: a posed frame while dragging, median ms: ' + ', '.join('%s %.1f' % (k, statistics.median([f.get(k) or 0 for f in log])) for k in keys)
              + '; one every %.1f ms' % statistics.median([b2['at'] - a2['at'] for a2, b2 in zip(log, log[1:])] or [0]))
    settled = b.wait_js('!window.__dessin.lowFrame && document.getElementById("view").width === %d && document.getElementById("view").height === %d' % tuple(full), 10, 0.02)
    if not settled:
        print('view: FAIL the picture after the drag is not the full-size one')
        status = 1
    # dessin's side alone: poses posted one after another, each waited for on the event stream
    port = int(re.search(r':(\d+)/', url).group(1))
    token = url.split('token=')[1]
    ev = socket.create_connection(('127.0.0.1', port))
    ev.sendall(('GET /events?token=%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n' % (token, port)).encode())
    evbuf = b''
    def wait_pose(v):
        global evbuf
        while True:
            for m in re.finditer(rb'"kind":"pose","v":(\d+)', evbuf):
                if int(m.group(1)) >= v: return
            evbuf = evbuf[-200:] + ev.recv(65536)
    pv = b.js('window.__dessin.poseVersion')
    n2 = 60
    t0 = time.time()
    for k in range(n2):
        deg = ax['min'] + (ax['max'] - ax['min']) * (0.2 + 0.6 * (k % 20) / 20.0)
        s = socket.create_connection(('127.0.0.1', port))
        body = ('0 %d %d %f' % (ji, ax['axis'], deg)).encode()
        s.sendall(('POST /pose?token=%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nContent-Length: %d\r\n\r\n' % (token, port, len(body))).encode() + body)
        while s.recv(4096): pass
        s.close()
        wait_pose(pv + k + 1)
    ev.close()
    print('view: dessin serves %.0f pose updates a second for the body at level 2 (POST, POSE with muscles and volume, subdivide, positions published)'
          % (n2 / (time.time() - t0)))

    # a 1,000,000-face mesh to the page
    d.p.send_signal(2)    # ends view-wait
    d.wait_for(r'interrupted', 30, stream='err')
    d.eval('(defparameter *big* (skin (loop for i below 1000 collect (translate (regular-plate 1000 10) 0 0 (* i 0.1)))))', 300)
    v = b.js('window.__dessin.drawnVersion')
    t0 = time.time()
    d.send('(show *big*)')
    b.wait_js('window.__dessin.drawnVersion === %d' % (v + 1), 300, 0.01)
    drawn = b.js('window.__dessin.drawnAt') / 1000.0
    f = b.js('window.__dessin.lastFetch')
    # the transfer alone, by a plain client
    port = int(re.search(r':(\d+)/', url).group(1))
    token = url.split('token=')[1]
    s = socket.create_connection(('127.0.0.1', port))
    t1 = time.time()
    s.sendall(('GET /data?token=%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n' % (token, port)).encode())
    got = 0
    while True:
        c = s.recv(1 << 22)
        if not c: break
        got += len(c)
    t2 = time.time()
    s.close()
    print('view: a %d-face mesh: %.1f MB reaches the page in %.0f ms (fetch to ArrayBuffer; a plain client %.0f ms); show to drawn %.2f s (loaded by %.2f s, in %.0f ms; one draw %.0f ms)'
          % (b.js('window.__dessin.state().solids[0].nf'), f['bytes'] / 1e6, f['ms'], (t2 - t1) * 1000, drawn - t0,
             b.js('window.__dessin.loadedAt') / 1000.0 - t0, b.js('window.__dessin.loadMs'), b.js('window.__dessin.drawMs')))
except Exception as e:
    print('view: FAIL %s' % e)
    status = 1
finally:
    if b: b.close()
    d.close()
sys.exit(status)

"""watch_test.py DESSIN -- `dessin --watch FILE`: a script edited twice while watched runs
three times, one header per run; an error in the middle is reported with its location and
shown as a banner while the page keeps the last good model; Ctrl-C ends the watch."""
import os, re, signal, socket, subprocess, sys, tempfile, time, json
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vlib import Browser, Report, free_port, Dessin

exe = os.path.abspath(sys.argv[1])
rep = Report()
tmp = tempfile.mkdtemp(prefix='dessin-watch-')
script = os.path.join(tmp, 'model.lisp')
helper = os.path.join(tmp, 'helper.lisp')

def write(path, text):
    with open(path, 'w') as f: f.write(text)

def get(port, path, token):
    s = socket.create_connection(('127.0.0.1', port), timeout=10)
    s.sendall(('GET %s?token=%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n' % (path, token, port)).encode())
    data = b''
    while True:
        c = s.recv(1 << 20)
        if not c: break
        data += c
    s.close()
    head, _, body = data.partition(b'\r\n\r\n')
    return int(head.split()[1]), body

def events(port, token):
    """The events a new page receives first (the model's version, the banner)."""
    s = socket.create_connection(('127.0.0.1', port), timeout=10)
    s.sendall(('GET /events?token=%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n' % (token, port)).encode())
    s.settimeout(0.5)
    data = b''
    try:
        while True:
            c = s.recv(65536)
            if not c: break
            data += c
    except socket.timeout:
        pass
    s.close()
    return [json.loads(l[6:]) for l in data.decode().split('\n') if l.startswith('data: ')]

def package_version(body):
    import struct
    magic, kind, version, jl = struct.unpack('<4I', body[:16])
    return version, json.loads(body[16:16 + jl])

write(helper, '(defparameter *rings* 6)\n')
write(script, '(load "%s")\n(format t "run one~%%")\n(show (skin (list (regular-plate *rings* 10) (translate (regular-plate *rings* 10) 0 0 20))) :name "one")\n' % helper)
port = free_port()
env = dict(os.environ, DESSIN_PORT=str(port))
p = subprocess.Popen([exe, '--watch', script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=tmp)
d = Dessin.__new__(Dessin)
d.p, d.out, d.err = p, b'', b''
b = None
try:
    m = d.wait_for(r'run one\n', 30)
    rep.check('--watch runs the file', m is not None, (d.out + d.err).decode()[-300:])
    url = d.viewer_url(10)
    token = url.split('token=')[1] if url else ''
    end = time.time() + 30
    while True:   # the URL is printed when show starts; the model is published when it ends
        st, body = get(port, '/data', token)
        if st == 200 or time.time() > end: break
        time.sleep(0.1)
    v1, meta1 = package_version(body) if st == 200 else (None, None)
    rep.check('the first run shows its model', st == 200 and meta1['title'] == 'one', str(st))
    if Browser.find():
        b = Browser(url)
        rep.check('the page draws the first run', b.wait_js('window.__dessin && window.__dessin.drawnVersion === %d' % v1, 60))
    # edit 1: an error on line 3
    time.sleep(0.3)
    write(script, '(load "%s")\n(format t "run two~%%")\n(car)\n(show (make-arm))\n' % helper)
    m = d.wait_for(r'model\.lisp:3:1: error: [^\n]*\n', 20, stream='err')
    rep.check('an error is reported with its location', m is not None, d.err.decode()[-300:])
    time.sleep(0.3)
    ev = events(port, token)
    banners = [e for e in ev if e.get('kind') == 'banner']
    rep.check('the banner carries the error', banners and 'model.lisp:3:1: error:' in banners[-1]['text'], str(ev))
    st, body = get(port, '/data', token)
    rep.check('the page keeps the last good model', st == 200 and package_version(body)[0] == v1, str(st))
    if b:
        ok = b.wait_js('!document.getElementById("banner").hidden && document.getElementById("banner").textContent.indexOf("model.lisp:3:1") >= 0', 10)
        px = b.js('window.__dessin.pixels()')
        rep.check('the open page shows the banner and still draws the last good model',
                  ok and b.js('window.__dessin.drawnVersion') == v1 and px['covered'] > 1000, str(px))
    # edit 2: the helper (a loaded file) changes and the script is good again
    time.sleep(0.3)
    write(script, '(load "%s")\n(format t "run three ~a~%%" *rings*)\n(show (skin (list (regular-plate *rings* 10) (translate (regular-plate *rings* 14) 0 0 30))) :name "three")\n' % helper)
    m = d.wait_for(r'run three 6\n', 20)
    rep.check('the edited script runs again', m is not None, d.out.decode()[-300:])
    heads = re.findall(rb';; --watch run (\d+) of ', d.out)
    rep.check('a script edited twice while watched ran three times', heads == [b'1', b'2', b'3'], str(heads))
    time.sleep(0.3)
    write(helper, '(defparameter *rings* 8)\n(setf *rings* 8)\n')
    m = d.wait_for(r'run three 8\n', 20)
    rep.check('a change of a loaded file runs the script again', m is not None, d.out.decode()[-300:])
    time.sleep(0.3)
    st, body = get(port, '/data', token)
    v3, meta3 = package_version(body)
    rep.check('show in the script updates the page', v3 > v1 and meta3['title'] == 'three', str(meta3.get('title')))
    ev = events(port, token)
    banners = [e for e in ev if e.get('kind') == 'banner']
    rep.check('a good run takes the banner away', banners and banners[-1]['text'] == '', str(banners))
    if b:
        ok = b.wait_js('document.getElementById("banner").hidden && window.__dessin.drawnVersion === %d' % v3, 10)
        rep.check('the open page follows: no banner, the new model', ok)
    heads = re.findall(rb';; --watch run (\d+) of ', d.out)
    rep.check('one header per run: four runs for four changes', heads == [b'1', b'2', b'3', b'4'], str(heads))
    p.send_signal(signal.SIGINT)
    try:
        rc = p.wait(10)
    except subprocess.TimeoutExpired:
        rc = None
    rep.check('Ctrl-C ends the watch', rc is not None, 'still running')
finally:
    if b: b.close()
    if p.poll() is None:
        p.kill()
        p.wait()
sys.exit(1 if rep.failed else 0)

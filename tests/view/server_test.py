"""server_test.py DESSIN -- the viewer's server under bad clients: garbage bytes, huge
headers, a slow client, 100 connections at once, clients gone mid-transfer; it listens on
loopback only, refuses requests without the token or with another Host or Origin, and the
REPL keeps working throughout."""
import os, re, socket, struct, sys, time, json
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vlib import Dessin, Report

exe = os.path.abspath(sys.argv[1])
rep = Report()
d = Dessin(exe)

def conn():
    return socket.create_connection(('127.0.0.1', port), timeout=20)

def exchange(raw, read_all=True):
    s = conn()
    s.sendall(raw)
    data = b''
    try:
        while True:
            c = s.recv(1 << 20)
            if not c: break
            data += c
    except (socket.timeout, ConnectionResetError):
        pass
    s.close()
    return data

def status(data):
    m = re.match(rb'HTTP/1\.1 (\d+) ', data)
    return int(m.group(1)) if m else None

def req(path, host=None, method='GET', extra='', body=b''):
    h = host if host is not None else '127.0.0.1:%d' % port
    head = '%s %s HTTP/1.1\r\n' % (method, path)
    if h: head += 'Host: %s\r\n' % h
    if body: head += 'Content-Length: %d\r\n' % len(body)
    return exchange((head + extra + '\r\n').encode() + body)

try:
    d.eval('(require "body")')
    d.eval('(defparameter *a* (make-arm))')
    d.send('(show *a* :level 4)')
    url = d.viewer_url()
    d.wait_for(r'#<solid', 60)   # show has published the model
    port = int(re.search(r':(\d+)/', url).group(1))
    token = url.split('token=')[1]
    rep.check('the server takes $DESSIN_PORT', port == d.port, '%d %d' % (port, d.port))
    T = '?token=' + token

    # listening on loopback only
    listening = []
    for line in open('/proc/net/tcp').read().splitlines()[1:] + (open('/proc/net/tcp6').read().splitlines()[1:] if os.path.exists('/proc/net/tcp6') else []):
        f = line.split()
        addr, prt = f[1].rsplit(':', 1)
        if int(prt, 16) == port and f[3] == '0A': listening.append(addr)
    rep.check('it listens on 127.0.0.1 only', listening == ['0100007F'], str(listening))

    r = req('/' + T)
    rep.check('the page with the token: 200', status(r) == 200 and b'<canvas' in r, r[:100])
    full = req('/data' + T)
    body = full.partition(b'\r\n\r\n')[2]
    m = re.search(rb'Content-Length: (\d+)', full)
    rep.check('the model with the token: 200 and all of it', status(full) == 200 and m and int(m.group(1)) == len(body) > 100000,
              '%s %d' % (full[:80], len(body)))
    rep.check('no token: 403', status(req('/')) == 403)
    rep.check('a wrong token: 403', status(req('/data?token=' + 'f' * 32)) == 403)
    rep.check('another Host: 403', status(req('/' + T, host='evil.example:%d' % port)) == 403)
    rep.check('a Host on another port: 403', status(req('/' + T, host='127.0.0.1:1')) == 403)
    rep.check('no Host: 400', status(req('/' + T, host='')) == 400)
    rep.check('localhost is a good Host', status(req('/' + T, host='localhost:%d' % port)) == 200)
    rep.check('another Origin: 403', status(req('/pose' + T, method='POST', extra='Origin: http://evil.example\r\n', body=b'0 0 1 5')) == 403)
    rep.check('a POST without the token: 403', status(req('/pose', method='POST', body=b'0 0 1 5')) == 403)
    rep.check('a GET of a POST path: 405', status(req('/pose' + T)) == 405)
    rep.check('an unknown path: 404', status(req('/nothing' + T)) == 404)
    rep.check('garbage: 400', status(exchange(bytes(range(256)) * 4 + b'\r\n\r\n')) == 400)
    rep.check('a bad request line: 400', status(exchange(b'GET\r\n\r\n')) == 400)
    rep.check('a NUL in the head: 400', status(exchange(b'GET /\x00 HTTP/1.1\r\nHost: x\r\n\r\n')) == 400)
    huge = ('GET /%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n' % (T, port) + 'X-Pad: ' + 'a' * 20000 + '\r\n\r\n').encode()
    rep.check('huge headers: 431', status(exchange(huge)) == 431)
    rep.check('a chunked body: 501', status(req('/pick' + T, method='POST', extra='Transfer-Encoding: chunked\r\n')) == 501)

    # a slow client does not hold up the others
    slow = conn()
    slow.sendall(b'GET /' + T.encode())
    t0 = time.time()
    r = req('/' + T)
    rep.check('a slow client does not block another', status(r) == 200 and time.time() - t0 < 2, '%.2f s' % (time.time() - t0))

    # 100 connections at once
    socks = [conn() for _ in range(100)]
    for s in socks:
        s.sendall(('GET /view.js%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n' % (T, port)).encode())
    ok = 0
    for s in socks:
        data = b''
        while True:
            c = s.recv(65536)
            if not c: break
            data += c
        if status(data) == 200 and data.endswith(b'})();\n'): ok += 1
        s.close()
    rep.check('100 connections at once are all answered', ok == 100, '%d of 100' % ok)

    # clients gone mid-transfer
    for i in range(20):
        s = conn()
        s.sendall(('GET /data%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n' % (T, port)).encode())
        s.recv(1000)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack('ii', 1, 0))   # a reset
        s.close()
    for i in range(5):
        s = conn()
        s.sendall(('GET /events%s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n' % (T, port)).encode())
        s.close()
    again = req('/data' + T)
    rep.check('after clients gone mid-stream the model is still served whole', again == full, '%d %d' % (len(again), len(full)))

    # the REPL kept working, and a new show reaches the server
    out = d.eval('(print (* 6 7))')
    rep.check('the REPL keeps working', out is not None and '42' in out.split(), out)
    d.eval('(show *a*)')
    r = req('/data' + T).partition(b'\r\n\r\n')[2]
    v = struct.unpack('<4I', r[:16])
    meta = json.loads(r[16:16 + v[3]])
    rep.check('a later show replaces the model', v[2] == 2 and meta['solids'][0]['level'] == 0 and meta['solids'][0]['nf'] == 769, str(v))
    slow.close()

    # a second dessin takes the next port
    d2 = Dessin(exe, port=port)
    d2.send('(show (skin (list (regular-plate 4 1) (translate (regular-plate 4 1) 0 0 1))))')
    u2 = d2.viewer_url(30)
    rep.check('a taken port: the next free one', u2 and ':%d/' % (port + 1) in u2 or (u2 and int(re.search(r':(\d+)/', u2).group(1)) > port), str(u2))
    d2.close()

    # Ctrl-C ends view-wait with "interrupted", and the REPL goes on
    start = len(d.err)
    d.send('(view-wait)')
    time.sleep(0.5)
    d.p.send_signal(2)
    m = d.wait_for(r'error: interrupted', 10, stream='err', start=start)
    out = d.eval('(print (* 7 6))')
    rep.check('Ctrl-C ends view-wait and the REPL goes on', m is not None and out is not None and '42' in out.split(),
              d.err[start:].decode()[-200:])

    # bad arguments to show and view-wait are Lisp errors naming the function
    out = d.eval('(handler-case (show 5) (error (c) (princ c)))')
    rep.check('show of a non-solid: an error naming SHOW', out and 'SHOW' in out and 'SOLID' in out, out)
    out = d.eval('(handler-case (show *a* :level -1) (error (c) (princ c)))')
    rep.check('show with a bad level: an error naming LEVEL', out and 'SHOW' in out and 'LEVEL' in out, out)
    out = d.eval('(handler-case (view-wait -1) (error (c) (princ c)))')
    rep.check('view-wait with a negative time: an error', out and 'VIEW-WAIT' in out, out)
finally:
    d.close()
sys.exit(1 if rep.failed else 0)

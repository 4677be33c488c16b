"""vlib.py -- what the viewer's tests share: a dessin REPL driven through a pipe, a tiny
WebSocket client (RFC 6455, client side, no extensions) for Chromium's DevTools protocol,
and headless Chromium itself. Python standard library only."""
import base64, json, os, re, select, shutil, socket, struct, subprocess, sys, tempfile, time, urllib.request

def free_port():
    s = socket.socket()
    s.bind(('127.0.0.1', 0))
    p = s.getsockname()[1]
    s.close()
    return p

class Dessin:
    """A dessin REPL on pipes: send forms, read stdout lines, find the viewer's address."""
    def __init__(self, exe, args=(), env=None, port=None):
        e = dict(os.environ)
        self.port = port or free_port()
        e['DESSIN_PORT'] = str(self.port)
        if env: e.update(env)
        self.p = subprocess.Popen([exe] + list(args), stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, env=e, cwd=os.environ.get('DESSIN_CWD'))
        self.out = b''
        self.err = b''
        self.url = None

    def send(self, text):
        self.p.stdin.write(text.encode() + b'\n')
        self.p.stdin.flush()

    def _pump(self, timeout):
        fds = [f for f in (self.p.stdout, self.p.stderr) if f]
        r, _, _ = select.select(fds, [], [], timeout)
        for f in r:
            chunk = os.read(f.fileno(), 65536)
            if f is self.p.stdout: self.out += chunk
            else: self.err += chunk
        return bool(r)

    def wait_for(self, pattern, timeout=30, stream='out', start=0):
        """The first match of the regular expression in stdout (or stderr) from byte START."""
        end = time.time() + timeout
        while True:
            buf = self.out if stream == 'out' else self.err
            m = re.search(pattern.encode(), buf[start:])
            if m: return m
            left = end - time.time()
            if left <= 0: return None
            if not self._pump(min(left, 0.2)) and self.p.poll() is not None:
                self._pump(0)
                buf = self.out if stream == 'out' else self.err
                m = re.search(pattern.encode(), buf[start:])
                return m

    def eval(self, form, timeout=60):
        """Evaluates FORM and returns what it printed (up to a marker line)."""
        mark = 'END-%d' % int(time.time() * 1e6)
        start = len(self.out)
        self.send(form)
        self.send('(format t "~a~%%" "%s")' % mark)
        m = self.wait_for(re.escape(mark) + r'\n', timeout, start=start)
        if not m: return None
        text = self.out[start:start + m.start()].decode()
        return text

    def viewer_url(self, timeout=60):
        m = self.wait_for(r'viewer: (http://127\.0\.0\.1:\d+/\?token=[0-9a-f]+)', timeout, stream='err')
        self.url = m.group(1).decode() if m else None
        return self.url

    def close(self):
        try:
            self.p.stdin.close()
        except Exception:
            pass
        try:
            self.p.wait(10)
        except Exception:
            self.p.kill()
            self.p.wait()

class WebSocket:
    def __init__(self, url):
        m = re.match(r'ws://([^/:]+):(\d+)(/.*)', url)
        host, port, path = m.group(1), int(m.group(2)), m.group(3)
        self.s = socket.create_connection((host, port), timeout=60)
        key = base64.b64encode(os.urandom(16)).decode()
        req = ('GET %s HTTP/1.1\r\nHost: %s:%d\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n'
               'Sec-WebSocket-Key: %s\r\nSec-WebSocket-Version: 13\r\n\r\n') % (path, host, port, key)
        self.s.sendall(req.encode())
        head = b''
        while b'\r\n\r\n' not in head:
            c = self.s.recv(1)
            if not c: raise IOError('websocket handshake: closed')
            head += c
        if b' 101 ' not in head.split(b'\r\n')[0]: raise IOError('websocket handshake: ' + head.decode(errors='replace'))
        self.buf = b''

    def send(self, text):
        data = text.encode()
        n = len(data)
        head = bytes([0x81])
        if n < 126: head += bytes([0x80 | n])
        elif n < 65536: head += bytes([0x80 | 126]) + struct.pack('>H', n)
        else: head += bytes([0x80 | 127]) + struct.pack('>Q', n)
        mask = os.urandom(4)
        self.s.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _read(self, n):
        while len(self.buf) < n:
            c = self.s.recv(1 << 20)
            if not c: raise IOError('websocket closed')
            self.buf += c
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv(self):
        msg = b''
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7f
            if n == 126: n = struct.unpack('>H', self._read(2))[0]
            elif n == 127: n = struct.unpack('>Q', self._read(8))[0]
            if b1 & 0x80: mask = self._read(4)
            data = self._read(n)
            op = b0 & 0x0f
            if op == 8: raise IOError('websocket closed by peer')
            if op in (9, 10): continue
            msg += data
            if b0 & 0x80: return msg.decode()

class Browser:
    """Headless Chromium with its DevTools protocol on one page."""
    CANDIDATES = ('chromium', 'chromium-browser', 'google-chrome')

    @classmethod
    def find(cls):
        for c in cls.CANDIDATES:
            p = shutil.which(c)
            if p: return p
        return None

    def __init__(self, url, width=900, height=700):
        exe = self.find()
        self.tmp = tempfile.mkdtemp(prefix='dessin-chromium-')
        self.p = subprocess.Popen([exe, '--headless', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader',
                                   '--enable-unsafe-swiftshader', '--disable-background-networking',
                                   '--disable-component-update', '--disable-sync', '--no-first-run',
                                   '--disable-dev-shm-usage', '--user-data-dir=' + self.tmp,
                                   '--window-size=%d,%d' % (width, height), '--remote-debugging-port=0',
                                   'about:blank'], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        err = b''
        end = time.time() + 60
        m = None
        while time.time() < end:
            r, _, _ = select.select([self.p.stderr], [], [], 0.5)
            if r:
                c = os.read(self.p.stderr.fileno(), 65536)
                if not c: break
                err += c
                m = re.search(rb'DevTools listening on (ws://127\.0\.0\.1:(\d+)/\S+)', err)
                if m: break
        if not m: raise IOError('chromium did not start: ' + err.decode(errors='replace')[-500:])
        port = int(m.group(2))
        pages = json.load(urllib.request.urlopen('http://127.0.0.1:%d/json/list' % port, timeout=30))
        page = [p for p in pages if p.get('type') == 'page'][0]
        self.ws = WebSocket(page['webSocketDebuggerUrl'])
        self.id = 0
        self.events = []
        self.console_errors = []
        self.call('Runtime.enable')
        self.call('Log.enable')
        self.call('Page.enable')
        self.call('Page.navigate', url=url)

    def _note(self, msg):
        m = msg.get('method')
        if m == 'Runtime.exceptionThrown':
            self.console_errors.append(msg['params']['exceptionDetails'].get('text', '') + ' ' +
                                       str(msg['params']['exceptionDetails'].get('exception', {}).get('description', '')))
        elif m == 'Runtime.consoleAPICalled' and msg['params'].get('type') == 'error':
            self.console_errors.append(' '.join(str(a.get('value', a.get('description', ''))) for a in msg['params']['args']))
        elif m == 'Log.entryAdded' and msg['params']['entry'].get('level') == 'error':
            self.console_errors.append(msg['params']['entry'].get('text', '') + ' ' + msg['params']['entry'].get('url', ''))
        self.events.append(msg)

    def call(self, method, **params):
        self.id += 1
        me = self.id
        self.ws.send(json.dumps({'id': me, 'method': method, 'params': params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get('id') == me:
                if 'error' in msg: raise IOError('%s: %s' % (method, msg['error']))
                return msg.get('result', {})
            self._note(msg)

    def js(self, expr, await_promise=False):
        r = self.call('Runtime.evaluate', expression=expr, returnByValue=True, awaitPromise=await_promise)
        if 'exceptionDetails' in r: raise IOError('js: %s: %s' % (expr, r['exceptionDetails']))
        return r['result'].get('value')

    def wait_js(self, expr, timeout=30, interval=0.1):
        end = time.time() + timeout
        while time.time() < end:
            v = self.js(expr)
            if v: return v
            time.sleep(interval)
        return None

    def click(self, x, y):
        for t in ('mouseMoved', 'mousePressed', 'mouseReleased'):
            self.call('Input.dispatchMouseEvent', type=t, x=x, y=y, button='left' if t != 'mouseMoved' else 'none',
                      buttons=1 if t == 'mousePressed' else 0, clickCount=1)

    def screenshot(self, path):
        r = self.call('Page.captureScreenshot', format='png')
        with open(path, 'wb') as f: f.write(base64.b64decode(r['data']))

    def close(self):
        try: self.call('Browser.close')
        except Exception: pass
        try: self.p.wait(10)
        except Exception:
            self.p.kill(); self.p.wait()
        shutil.rmtree(self.tmp, ignore_errors=True)

class Report:
    def __init__(self): self.failed = 0
    def check(self, name, ok, why=''):
        if ok: print('PASS ' + name)
        else:
            self.failed += 1
            print('FAIL %s: %s' % (name, why))
        sys.stdout.flush()
        return ok

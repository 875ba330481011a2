// A second local origin for the confinement tests: another port, so another origin,
// that answers anyone (CORS open, cross-origin resources allowed) with a secret:
// as text at any path, as a classic script at /classic.js, as a module at
// /module.js, as an event stream at /events, and as a WebSocket message at /socket.
// It records every request, so a test can say that none arrived.
import { createHash } from 'node:crypto';
import http from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Duplex } from 'node:stream';

export const SECRET = 'the other origin answered';

export interface OtherOrigin {
  url: string;
  /** Every request it was sent (method and path), WebSocket upgrades among them. */
  requests: string[];
  close(): Promise<void>;
}

const OPEN = {
  'Access-Control-Allow-Origin': '*',
  'Cross-Origin-Resource-Policy': 'cross-origin',
  'Cache-Control': 'no-store',
};

function body(path: string): { type: string; text: string } {
  if (path.startsWith('/classic.js'))
    return { type: 'text/javascript', text: `self.leaked = ${JSON.stringify(SECRET)};` };
  if (path.startsWith('/module.js'))
    return { type: 'text/javascript', text: `export const secret = ${JSON.stringify(SECRET)};` };
  if (path.startsWith('/events')) return { type: 'text/event-stream', text: `data: ${SECRET}\n\n` };
  return { type: 'text/plain', text: SECRET };
}

/** The handshake's accept key (RFC 6455, section 4.2.2). */
function acceptKey(key: string): string {
  return createHash('sha1').update(`${key}258EAFA5-E914-47DA-95CA-C5AB0DC85B11`).digest('base64');
}

/** One unmasked text frame, short enough for a one-byte length. */
function textFrame(text: string): Buffer {
  const payload = Buffer.from(text);
  return Buffer.concat([Buffer.from([0x81, payload.length]), payload]);
}

export async function startOtherOrigin(): Promise<OtherOrigin> {
  const requests: string[] = [];
  const sockets = new Set<Duplex>(); // upgraded connections, which the server no longer tracks
  const server = http.createServer((req, res) => {
    requests.push(`${req.method} ${req.url}`);
    const { type, text } = body(req.url ?? '/');
    res.writeHead(200, { ...OPEN, 'Content-Type': type });
    res.end(text);
  });
  server.on('upgrade', (req, socket) => {
    requests.push(`UPGRADE ${req.url}`);
    sockets.add(socket);
    socket.write(
      'HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n' +
        `Sec-WebSocket-Accept: ${acceptKey(String(req.headers['sec-websocket-key']))}\r\n\r\n`,
    );
    socket.write(textFrame(SECRET));
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return {
    url: `http://127.0.0.1:${port}`,
    requests,
    close: () =>
      new Promise((resolve) => {
        server.closeAllConnections();
        for (const socket of sockets) socket.destroy();
        server.close(() => resolve());
      }),
  };
}

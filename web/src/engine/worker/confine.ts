// Student code must reach nothing but the site it runs on (docs/design.md, Security).
// Where the site is served with its Content Security Policy (a header from the dev
// and static servers, or from the site's service worker) the browser enforces that;
// where it is not, this does. Everywhere, it is what gives a student who tries a
// message that says why.
//
// `confineToSite()` runs first in each thread that runs student code (the render
// thread and the check thread), before any student module loads. It replaces, in
// the thread's global scope and wherever else a copy could be found:
// - the calls that reach a URL (fetch, XMLHttpRequest, importScripts, Worker) with
//   ones that refuse any URL outside the site, and Workers made from Blobs, whose
//   text nothing here has seen;
// - the ones that reach a host with no URL of the site (WebSocket, EventSource,
//   WebTransport, the Cache API, FontFace), the site's other tabs (IndexedDB,
//   BroadcastChannel) with ones that always refuse;
// - the ways to run a string as code (eval, the Function constructors, setTimeout
//   with a string), through which a module could write an import() no parser saw.
// Static imports and import() are syntax, not calls: student-code.ts refuses them
// before a module loads.

const SITE_ONLY = 'a stage may reach only this site';

/** The error every refused call throws or rejects with. */
export function blocked(what: string): Error {
  return new Error(`${what} is blocked by the site's policy: ${SITE_ONLY} (${self.location.origin})`);
}

/** Whether `url` (relative to the thread's script) names a resource of this site. */
function onSite(url: string | URL): boolean {
  try {
    return new URL(url, self.location.href).origin === self.location.origin;
  } catch {
    return false;
  }
}

/** Puts `value` wherever `name` is defined on `object` or its prototypes, for good. */
function replace(object: object, name: string, value: unknown): void {
  for (let o: object | null = object; o; o = Object.getPrototypeOf(o)) {
    if (Object.hasOwn(o, name)) {
      Object.defineProperty(o, name, { value, writable: false, configurable: false, enumerable: false });
    }
  }
}

type Global = Record<string, unknown>;

function confineFetch(scope: Global): void {
  const fetch = scope.fetch as typeof globalThis.fetch;
  replace(scope, 'fetch', function siteFetch(input: RequestInfo | URL, init?: RequestInit) {
    const url = input instanceof Request ? input.url : String(input);
    return onSite(url) ? fetch.call(scope, input, init) : Promise.reject(blocked(`fetch(${url})`));
  });
}

function confineXHR(scope: Global): void {
  const XHR = scope.XMLHttpRequest as typeof XMLHttpRequest | undefined;
  if (!XHR) return;
  const open = XHR.prototype.open as (...args: unknown[]) => void;
  replace(
    XHR.prototype,
    'open',
    function siteOpen(this: XMLHttpRequest, method: string, url: string | URL, ...rest: unknown[]) {
      if (!onSite(url)) throw blocked(`XMLHttpRequest to ${String(url)}`);
      return open.call(this, method, url, ...rest);
    },
  );
}

function confineImportScripts(scope: Global): void {
  const importScripts = scope.importScripts as ((...urls: string[]) => void) | undefined;
  if (!importScripts) return;
  replace(scope, 'importScripts', function siteImportScripts(...urls: string[]) {
    const away = urls.find((url) => !onSite(url));
    if (away !== undefined) throw blocked(`importScripts(${away})`);
    return importScripts.apply(scope, urls);
  });
}

/** Workers from the site's own scripts only: a Blob's script would run unconfined. */
function confineWorkers(scope: Global): void {
  if (!scope.Worker) return;
  const BrowserWorker = scope.Worker as typeof globalThis.Worker;
  const SiteWorker = function Worker(url: string | URL, options?: WorkerOptions) {
    if (!new.target) throw new TypeError("Worker must be called with 'new'");
    const href = String(url);
    if (!onSite(href) || href.startsWith('blob:')) throw blocked(`a Worker from ${href}`);
    return new BrowserWorker(url, options);
  };
  SiteWorker.prototype = BrowserWorker.prototype;
  replace(scope, 'Worker', SiteWorker);
}

/** A constructor that refuses whatever it is given, with `prototype` kept for instanceof. */
function refusing(name: string, what: string, prototype: unknown): unknown {
  // A function, not an arrow: `new WebSocket(url)` must reach it and throw the
  // policy's message, and an arrow is no constructor.
  function refuse(): never {
    throw blocked(what);
  }
  Object.defineProperty(refuse, 'name', { value: name });
  refuse.prototype = prototype;
  return refuse;
}

// BroadcastChannel reaches the site's other tabs, which nothing here talks to.
const NO_SITE_URL = ['WebSocket', 'WebSocketStream', 'EventSource', 'WebTransport', 'FontFace', 'BroadcastChannel'];

function removeHostConnections(scope: Global): void {
  for (const name of NO_SITE_URL) {
    if (name in scope)
      replace(scope, name, refusing(name, name, (scope[name] as { prototype?: object } | undefined)?.prototype));
  }
  // caches.add(url) fetches, outside fetch(); IndexedDB is the storage every tab of
  // the site shares. Nothing of the site's uses either here.
  for (const [name, what] of STORES) if (name in scope) refuseGetter(scope, name, what);
}

const STORES = [
  ['caches', 'the Cache API'],
  ['indexedDB', 'IndexedDB'],
] as const;

/** Makes reading `name` throw, wherever it is defined on `object` or its prototypes. */
function refuseGetter(object: object, name: string, what: string): void {
  for (let o: object | null = object; o; o = Object.getPrototypeOf(o)) {
    if (Object.hasOwn(o, name)) {
      Object.defineProperty(o, name, {
        get: () => {
          throw blocked(what);
        },
        configurable: false,
      });
    }
  }
}

/** The constructors that compile a string: Function and its async and generator kin. */
function codeConstructors(): FunctionConstructor[] {
  return [
    Function,
    Object.getPrototypeOf(async () => {}).constructor,
    Object.getPrototypeOf(function* () {}).constructor,
    Object.getPrototypeOf(async function* () {}).constructor,
  ];
}

function removeStringCode(scope: Global): void {
  replace(scope, 'eval', refusing('eval', 'eval()', undefined));
  for (const F of codeConstructors()) {
    const refuse = refusing(F.name, `new ${F.name}()`, F.prototype);
    // Their prototypes' own `constructor`, not the one Object.prototype has.
    Object.defineProperty(F.prototype, 'constructor', { value: refuse, writable: false, configurable: false });
    if (scope[F.name] === F) replace(scope, F.name, refuse);
  }
  for (const name of ['setTimeout', 'setInterval']) {
    const timer = scope[name] as (handler: unknown, ...rest: unknown[]) => number;
    replace(scope, name, function siteTimer(handler: unknown, ...rest: unknown[]) {
      if (typeof handler !== 'function') throw blocked(`${name} with a string of code`);
      return timer.call(scope, handler, ...rest);
    });
  }
}

let confined = false;

/** Confines this thread to the site, once. */
export function confineToSite(scope: Global = self as unknown as Global): void {
  if (confined) return;
  confined = true;
  confineFetch(scope);
  confineXHR(scope);
  confineImportScripts(scope);
  confineWorkers(scope);
  removeHostConnections(scope);
  removeStringCode(scope);
}

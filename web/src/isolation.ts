// Cross-origin isolation on any host. A page served with COOP/COEP is isolated and
// has shared memory. A page from a host that cannot send those headers (GitHub Pages)
// registers the site's service worker (public/coi-serviceworker.js), which serves
// the site again with them, and reloads once; after that reload it is isolated.
// Where service workers are unavailable or the reload did not isolate the page, it
// runs on the transfer path, and `isolationNote()` says why.

const SERVICE_WORKER = './coi-serviceworker.js';
/** Set for the one reload, so that a page the worker cannot isolate does not loop. */
const RELOADED = 'easel:isolation-reload';

let note = '';

/** Why the page is not cross-origin isolated; empty when it is. */
export function isolationNote(): string {
  return note;
}

/** Runs `use` on the page's session storage; false where the browser refuses it
 * (site data blocked: then even reading window.sessionStorage throws; or full). */
function withSession(use: (store: Storage) => void): boolean {
  try {
    use(window.sessionStorage);
    return true;
  } catch {
    return false;
  }
}

/**
 * Resolves once the page can start: 'isolated', or 'not isolated' (see
 * isolationNote). Never resolves when it reloads the page to be isolated. Never
 * rejects: whatever fails, the page can start on the transfer path.
 */
export async function isolatePage(): Promise<'isolated' | 'not isolated'> {
  if (self.crossOriginIsolated) {
    withSession((store) => store.removeItem(RELOADED));
    return 'isolated';
  }
  if (!window.isSecureContext || !('serviceWorker' in navigator)) {
    note = 'service workers are unavailable here';
    return 'not isolated';
  }
  // The reload is marked in session storage, so that it happens once: where the
  // mark cannot be kept, it is not tried.
  const noSession = 'the browser keeps no session storage for the site, so the page cannot reload to be isolated';
  let reloaded = false;
  if (!withSession((store) => (reloaded = store.getItem(RELOADED) !== null))) {
    note = noSession;
    return 'not isolated';
  }
  if (reloaded) {
    withSession((store) => store.removeItem(RELOADED));
    note = 'the service worker did not isolate the page';
    return 'not isolated';
  }
  try {
    const registration = await navigator.serviceWorker.register(SERVICE_WORKER, { type: 'module', scope: './' });
    // A browser that refuses registration may resolve with no registration at all.
    if (!registration) throw new Error('registration was refused');
    await activated(registration);
  } catch (error) {
    note = `the service worker did not start (${error instanceof Error ? error.message : String(error)})`;
    return 'not isolated';
  }
  if (!withSession((store) => store.setItem(RELOADED, '1'))) {
    note = noSession;
    return 'not isolated';
  }
  location.reload();
  return new Promise(() => {});
}

/** How long a service worker may take to install before the page starts without it. */
const ACTIVATION_WAIT_MS = 10_000;

/** Resolves once the registration's worker is active; rejects if it fails to
 * install (becomes redundant) or takes too long. */
function activated(registration: ServiceWorkerRegistration): Promise<void> {
  if (registration.active) return Promise.resolve();
  const worker = registration.installing ?? registration.waiting;
  if (!worker) return Promise.reject(new Error('it has no worker'));
  return new Promise((resolve, reject) => {
    const timer = setTimeout(
      () => reject(new Error(`not active after ${ACTIVATION_WAIT_MS / 1000} s`)),
      ACTIVATION_WAIT_MS,
    );
    worker.addEventListener('statechange', () => {
      if (worker.state === 'activated') resolve();
      else if (worker.state === 'redundant') reject(new Error('it failed to install'));
      else return;
      clearTimeout(timer);
    });
  });
}

// @ts-check
// How every script and test here launches Debian's Chromium: the one browser the
// project runs on (scripts/setup.sh installs it), with nothing of its own that
// would reach the network or differ from run to run.
export const CHROMIUM = {
  executablePath: '/usr/bin/chromium',
  args: [
    '--no-sandbox',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    '--no-first-run',
  ],
};

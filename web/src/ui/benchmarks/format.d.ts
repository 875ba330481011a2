export function count(n: number): string;
export function fps(n: number): string;
export function ms(n: number): string;
export function percent(share: number): string;
export function diff(n: number): string;
export function psnr(db: number | null): string;
export function mib(bytes: number): string;
export function mib2(bytes: number): string;
/** "Chromium 156 (headless)"; with the full version the browser reported, that instead of 156. */
export function browserName(userAgent: string, version?: string): string;
export function capitalized(word: string): string;

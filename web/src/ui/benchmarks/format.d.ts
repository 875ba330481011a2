export function count(n: number): string;
export function fps(n: number): string;
export function ms(n: number): string;
export function percent(share: number): string;
export function diff(n: number): string;
export function psnr(db: number | null): string;
export function mib(bytes: number): string;
export function browserName(userAgent: string): string;
export function capitalized(word: string): string;

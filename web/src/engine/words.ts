// Lists in messages: a long one is cut short, and says so.

/** The first `max` items joined by commas; past them "…" and how many more there are. */
export function firstFew(items: readonly string[], max: number): string {
  if (items.length <= max) return items.join(', ');
  return `${items.slice(0, max).join(', ')}, … (${items.length - max} more)`;
}

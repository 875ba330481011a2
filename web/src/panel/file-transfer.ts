// Files in and out of the browser: the code file as a download, and a file the
// student picked read as text. What the file holds is code-file.ts's business.
import { formatCount, h } from '../ui/dom';
import { MAX_CODE_FILE_BYTES, codeFileName, writeCodeFile, type CodeByTab } from './code-file';

/** Offers every tab's code as one JSON file; returns the file's name. */
export function downloadCode(lab: string, code: CodeByTab): string {
  const now = new Date();
  const name = codeFileName(lab, now);
  const url = URL.createObjectURL(new Blob([writeCodeFile(lab, code, now)], { type: 'application/json' }));
  const link = h('a', { href: url, download: name, hidden: true });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
  return name;
}

export type PickedFile = { name: string; text: string } | { name: string; error: string };

/** The file picked in `input`, as text (null when none was picked); the input is
 * emptied, so that picking the same file again reads it again. A file too big to
 * be a code file is not read at all. */
export async function readPicked(input: HTMLInputElement): Promise<PickedFile | null> {
  const file = input.files?.[0];
  input.value = '';
  if (!file) return null;
  if (file.size > MAX_CODE_FILE_BYTES) {
    const error = `it is ${formatCount(file.size)} bytes, more than the 16 MiB (${formatCount(MAX_CODE_FILE_BYTES)} bytes) a code file may be`;
    return { name: file.name, error };
  }
  try {
    return { name: file.name, text: await file.text() };
  } catch (error) {
    return { name: file.name, error: error instanceof Error ? error.message : String(error) };
  }
}

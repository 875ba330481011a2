// Dropping a model file onto the canvas loads it, like "Open OBJ/PLY…".
const hasFiles = (e: DragEvent) => e.dataTransfer?.types.includes('Files') ?? false;

export function acceptFileDrops(element: HTMLElement, onFile: (file: File) => void): void {
  let depth = 0; // dragenter/dragleave fire for children too
  element.addEventListener('dragenter', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth++;
    element.classList.add('dropping');
  });
  element.addEventListener('dragover', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    e.dataTransfer!.dropEffect = 'copy';
  });
  element.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) element.classList.remove('dropping');
  });
  element.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    element.classList.remove('dropping');
    const file = e.dataTransfer?.files[0];
    if (file) onFile(file);
  });
}

/** A file dropped anywhere else on the page (a near miss of the canvas) loads the
 * same way, instead of the browser leaving the page to show the file. Drops that a
 * part of the page took already (the code editor takes text) are left alone. */
export function acceptPageDrops(onFile: (file: File) => void): void {
  window.addEventListener('dragover', (e) => {
    if (hasFiles(e) && !e.defaultPrevented) e.preventDefault();
  });
  window.addEventListener('drop', (e) => {
    if (!hasFiles(e) || e.defaultPrevented) return;
    e.preventDefault();
    const file = e.dataTransfer?.files[0];
    if (file) onFile(file);
  });
}

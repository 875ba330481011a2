// Dropping a model file onto the canvas loads it, like "Open OBJ/PLY…".
export function acceptFileDrops(element: HTMLElement, onFile: (file: File) => void): void {
  let depth = 0; // dragenter/dragleave fire for children too
  const hasFiles = (e: DragEvent) => e.dataTransfer?.types.includes('Files') ?? false;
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

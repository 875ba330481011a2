// Never returns: the grader must stop it and fail every check it hangs in.
export default function stage(frame) {
  for (let i = 0; ; i++) frame.positions[0] = i;
}

// Its top level never finishes: the stage never even loads.
while (true) {}
export default function stage() {}

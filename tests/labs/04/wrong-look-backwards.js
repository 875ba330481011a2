// The forward axis from the target to the eye: the camera looks away from what it
// should see, and the world comes out mirrored.
export const changes = [['subtract([0, 0, 0], target, eye)', 'subtract([0, 0, 0], eye, target)']];

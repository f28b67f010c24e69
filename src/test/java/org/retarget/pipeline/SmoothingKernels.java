package org.retarget.pipeline;

/** {@link DeviationSmoothing}'s quaternion of an Euler triple, for benchmarks outside its package. */
public final class SmoothingKernels {
    private SmoothingKernels() {
    }

    /** The unit quaternion (w, x, y, z) of the intrinsic rotation of {@code angles} about {@code axes} (0 x, 1 y, 2 z). */
    public static void eulerQuaternion(double[] angles, int[] axes, double[] q) {
        DeviationSmoothing.eulerQuaternion(angles, 0, new int[] {0, 1, 2}, axes, q);
    }
}

package org.retarget.skeleton;

/**
 * Forward kinematics (eq. (1) extended to a frame): for each joint {@code j} with parent {@code p},
 * {@code Rg_j = Rg_p · R_j} and {@code x_j = x_p + Rg_p · t_j}, where {@code R_j} is the product of
 * its rotation channels in listed order (intrinsic) and {@code t_j} its local translation (OFFSET
 * with position channels substituted). A root's parent is the fictive origin v0 with identity
 * rotation. Angles in radians.
 *
 * <p>An instance holds preallocated buffers and is not thread-safe; the results stay valid until
 * the next call to {@link #compute}.
 */
public final class ForwardKinematics {
    private final Skeleton skeleton;
    private final int n;
    /** World positions, three per vertex. */
    private final double[] positions;
    /** World rotations, nine per vertex (row-major); for an End Site, its parent's. */
    private final double[] rotations;

    public ForwardKinematics(Skeleton skeleton) {
        this.skeleton = skeleton;
        this.n = skeleton.vertexCount();
        this.positions = new double[3 * n];
        this.rotations = new double[9 * n];
    }

    public Skeleton skeleton() {
        return skeleton;
    }

    /** Computes world positions and rotations of every vertex for one frame row. */
    public ForwardKinematics compute(double[] row) {
        double[] local = new double[9];
        double[] tmp = new double[9];
        for (int v = 0; v < n; v++) {
            int p = skeleton.parent(v);
            double tx = skeleton.offset(v, 0);
            double ty = skeleton.offset(v, 1);
            double tz = skeleton.offset(v, 2);
            setIdentity(local);
            int start = skeleton.channelStart(v);
            int count = skeleton.channelCount(v);
            for (int k = 0; k < count; k++) {
                Channel c = skeleton.channel(v, k);
                double value = row[start + k];
                if (c.isRotation()) {
                    rotateRight(local, c.axis(), value, tmp);
                } else if (c.axis() == 0) {
                    tx = value;
                } else if (c.axis() == 1) {
                    ty = value;
                } else {
                    tz = value;
                }
            }
            if (p < 0) {
                positions[3 * v] = tx;
                positions[3 * v + 1] = ty;
                positions[3 * v + 2] = tz;
                System.arraycopy(local, 0, rotations, 9 * v, 9);
            } else {
                int r = 9 * p;
                double[] g = rotations;
                positions[3 * v] = positions[3 * p] + g[r] * tx + g[r + 1] * ty + g[r + 2] * tz;
                positions[3 * v + 1] = positions[3 * p + 1] + g[r + 3] * tx + g[r + 4] * ty + g[r + 5] * tz;
                positions[3 * v + 2] = positions[3 * p + 2] + g[r + 6] * tx + g[r + 7] * ty + g[r + 8] * tz;
                multiply(g, r, local, rotations, 9 * v);
            }
        }
        return this;
    }

    /** World positions of the last {@link #compute}, three per vertex; owned by this object. */
    public double[] positions() {
        return positions;
    }

    /** World rotations of the last {@link #compute}, nine per vertex, row-major; owned by this object. */
    public double[] rotations() {
        return rotations;
    }

    /** All vertex positions of every frame, {@code frames × vertices × 3}, as a new array. */
    public static double[] positionsOfAllFrames(Motion motion) {
        Skeleton s = motion.skeleton();
        ForwardKinematics fk = new ForwardKinematics(s);
        int stride = 3 * s.vertexCount();
        double[] out = new double[motion.frameCount() * stride];
        double[] row = new double[s.channelCount()];
        for (int t = 0; t < motion.frameCount(); t++) {
            fk.compute(motion.copyFrame(t, row));
            System.arraycopy(fk.positions, 0, out, t * stride, stride);
        }
        return out;
    }

    private static void setIdentity(double[] m) {
        m[0] = 1; m[1] = 0; m[2] = 0;
        m[3] = 0; m[4] = 1; m[5] = 0;
        m[6] = 0; m[7] = 0; m[8] = 1;
    }

    /** {@code m ← m · R_axis(angle)}, right-handed rotation matrices. */
    static void rotateRight(double[] m, int axis, double angle, double[] tmp) {
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        System.arraycopy(m, 0, tmp, 0, 9);
        for (int row = 0; row < 3; row++) {
            int i = 3 * row;
            double a0 = tmp[i];
            double a1 = tmp[i + 1];
            double a2 = tmp[i + 2];
            switch (axis) {
                case 0 -> {
                    m[i + 1] = a1 * c + a2 * s;
                    m[i + 2] = -a1 * s + a2 * c;
                }
                case 1 -> {
                    m[i] = a0 * c - a2 * s;
                    m[i + 2] = a0 * s + a2 * c;
                }
                default -> {
                    m[i] = a0 * c + a1 * s;
                    m[i + 1] = -a0 * s + a1 * c;
                }
            }
        }
    }

    /** {@code out[o..o+9) = a[ao..ao+9) · b}. */
    private static void multiply(double[] a, int ao, double[] b, double[] out, int o) {
        for (int row = 0; row < 3; row++) {
            double a0 = a[ao + 3 * row];
            double a1 = a[ao + 3 * row + 1];
            double a2 = a[ao + 3 * row + 2];
            out[o + 3 * row] = a0 * b[0] + a1 * b[3] + a2 * b[6];
            out[o + 3 * row + 1] = a0 * b[1] + a1 * b[4] + a2 * b[7];
            out[o + 3 * row + 2] = a0 * b[2] + a1 * b[5] + a2 * b[8];
        }
    }
}

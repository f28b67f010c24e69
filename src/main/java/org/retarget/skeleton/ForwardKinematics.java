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
    /** Per vertex: parent, first column, channel count; the skeleton's offsets. */
    private final int[] parents;
    private final int[] starts;
    private final int[] counts;
    private final double[] offsets;
    /** Per column: the axis (0, 1, 2) plus 3 for a rotation channel. */
    private final byte[] kinds;
    /** The local rotation of the vertex being computed. */
    private final double[] local = new double[9];
    /** Per vertex, whether {@link #computeChanged} recomputes it. */
    private final boolean[] changed;

    public ForwardKinematics(Skeleton skeleton) {
        this.skeleton = skeleton;
        this.n = skeleton.vertexCount();
        this.positions = new double[3 * n];
        this.rotations = new double[9 * n];
        this.parents = new int[n];
        this.starts = new int[n];
        this.counts = new int[n];
        this.offsets = skeleton.offsets();
        this.kinds = new byte[skeleton.channelCount()];
        this.changed = new boolean[n];
        for (int v = 0; v < n; v++) {
            parents[v] = skeleton.parent(v);
            starts[v] = skeleton.channelStart(v);
            counts[v] = skeleton.channelCount(v);
            for (int k = 0; k < counts[v]; k++) {
                Channel c = skeleton.channel(v, k);
                kinds[starts[v] + k] = (byte) (c.axis() + (c.isRotation() ? 3 : 0));
            }
        }
    }

    public Skeleton skeleton() {
        return skeleton;
    }

    /**
     * Computes world positions and rotations of every vertex for one frame row: the local
     * rotation {@code R_j = R_c1 · R_c2 · R_c3} in listed order, then {@code Rg_j = Rg_p · R_j}
     * and {@code x_j = x_p + Rg_p · t_j} (the order of operations, and so every bit of the result,
     * is fixed: golden files depend on it).
     */
    public ForwardKinematics compute(double[] row) {
        // a method per vertex: this loop is short, so a cold run compiles no copy of it on the stack
        for (int v = 0; v < n; v++) {
            vertex(v, row);
        }
        return this;
    }

    /**
     * {@link #compute} of the vertices {@code path} only, in that order (each after its parent, as
     * {@link #pathsTo} lists them); the others keep what the last call left.
     */
    public ForwardKinematics compute(double[] row, int[] path) {
        for (int v : path) {
            vertex(v, row);
        }
        return this;
    }

    /**
     * {@link #compute}(row) when this object holds the result for {@code previousRow}: only the
     * vertices whose channels differ from it (bit for bit), and those below them, are recomputed;
     * the result is the same bit for bit.
     */
    public ForwardKinematics computeChanged(double[] row, double[] previousRow) {
        boolean[] redo = changed;
        for (int v = 0; v < n; v++) {
            int p = parents[v];
            redo[v] = (p >= 0 && redo[p]) || channelsDiffer(v, row, previousRow);
            if (redo[v]) {
                vertex(v, row);
            }
        }
        return this;
    }

    /**
     * {@link #compute}(row) taking the world rotations from {@code other}, which holds the result
     * for {@code otherRow} on a skeleton of the same tree and channels (other offsets), when every
     * rotation channel of {@code row} equals {@code otherRow}'s bit for bit (the rotations depend on
     * nothing else); else {@link #compute}(row). The same result bit for bit, without the
     * trigonometry.
     */
    public ForwardKinematics computeWithRotationsOf(double[] row, ForwardKinematics other, double[] otherRow) {
        if (other.n != n || !java.util.Arrays.equals(other.kinds, kinds) || !java.util.Arrays.equals(other.parents, parents)
                || !java.util.Arrays.equals(other.counts, counts) || !rotationsEqual(row, otherRow)) {
            return compute(row);
        }
        System.arraycopy(other.rotations, 0, rotations, 0, rotations.length);
        for (int v = 0; v < n; v++) {
            position(v, row);
        }
        return this;
    }

    /** The vertices on the paths from the roots to {@code vertices}, ascending (parents first in a BVH tree). */
    public static int[] pathsTo(Skeleton skeleton, int... vertices) {
        boolean[] on = new boolean[skeleton.vertexCount()];
        for (int v : vertices) {
            for (int u = v; u >= 0 && !on[u]; u = skeleton.parent(u)) {
                on[u] = true;
            }
        }
        return java.util.stream.IntStream.range(0, on.length).filter(u -> on[u]).toArray();
    }

    private boolean channelsDiffer(int v, double[] row, double[] previousRow) {
        for (int c = starts[v], end = starts[v] + counts[v]; c < end; c++) {
            if (Double.doubleToRawLongBits(row[c]) != Double.doubleToRawLongBits(previousRow[c])) {
                return true;
            }
        }
        return false;
    }

    private boolean rotationsEqual(double[] row, double[] otherRow) {
        for (int c = 0; c < kinds.length; c++) {
            if (kinds[c] >= 3 && Double.doubleToRawLongBits(row[c]) != Double.doubleToRawLongBits(otherRow[c])) {
                return false;
            }
        }
        return true;
    }

    /** x_v of {@code row} from its parent's position and world rotation (x_v = x_p + Rg_p · t_v). */
    private void position(int v, double[] row) {
        final double[] x = positions;
        final double[] g = rotations;
        int p = parents[v];
        double tx = offsets[3 * v];
        double ty = offsets[3 * v + 1];
        double tz = offsets[3 * v + 2];
        for (int c = starts[v], end = starts[v] + counts[v]; c < end; c++) {
            int kind = kinds[c];
            if (kind == 0) {
                tx = row[c];
            } else if (kind == 1) {
                ty = row[c];
            } else if (kind == 2) {
                tz = row[c];
            }
        }
        if (p < 0) {
            x[3 * v] = tx;
            x[3 * v + 1] = ty;
            x[3 * v + 2] = tz;
        } else {
            int q = 9 * p;
            x[3 * v] = x[3 * p] + g[q] * tx + g[q + 1] * ty + g[q + 2] * tz;
            x[3 * v + 1] = x[3 * p + 1] + g[q + 3] * tx + g[q + 4] * ty + g[q + 5] * tz;
            x[3 * v + 2] = x[3 * p + 2] + g[q + 6] * tx + g[q + 7] * ty + g[q + 8] * tz;
        }
    }

    /** x_v and Rg_v of {@code row}, from its parent's (computed before it). */
    private void vertex(int v, double[] row) {
        position(v, row);
        final double[] g = rotations;
        int p = parents[v];
        double[] m = local;
        m[0] = 1; m[1] = 0; m[2] = 0;
        m[3] = 0; m[4] = 1; m[5] = 0;
        m[6] = 0; m[7] = 0; m[8] = 1;
        for (int c = starts[v], end = starts[v] + counts[v]; c < end; c++) {
            int kind = kinds[c];
            if (kind >= 3) {
                rotateRight(m, 0, kind - 3, row[c]);
            }
        }
        int r = 9 * v;
        if (p < 0) {
            System.arraycopy(m, 0, g, r, 9);
        } else {
            int q = 9 * p;
            for (int i = 0; i < 9; i += 3) {
                double a0 = g[q + i];
                double a1 = g[q + i + 1];
                double a2 = g[q + i + 2];
                g[r + i] = a0 * m[0] + a1 * m[3] + a2 * m[6];
                g[r + i + 1] = a0 * m[1] + a1 * m[4] + a2 * m[7];
                g[r + i + 2] = a0 * m[2] + a1 * m[5] + a2 * m[8];
            }
        }
    }

    /** World positions of the last {@link #compute}, three per vertex; owned by this object. */
    public double[] positions() {
        return positions;
    }

    /** World rotations of the last {@link #compute}, nine per vertex, row-major; owned by this object. */
    public double[] rotations() {
        return rotations;
    }

    /** The distance between vertices {@code a} and {@code b} of {@code positions} (three per vertex). */
    public static double distance(double[] positions, int a, int b) {
        double dx = positions[3 * a] - positions[3 * b];
        double dy = positions[3 * a + 1] - positions[3 * b + 1];
        double dz = positions[3 * a + 2] - positions[3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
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

    /** {@code m[o..o+9) ← m[o..o+9) · R_axis(angle)}, right-handed rotation matrices, in place. */
    static void rotateRight(double[] m, int o, int axis, double angle) {
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        // R_x mixes columns 1 and 2, R_y columns 2 and 0, R_z columns 0 and 1
        int i = axis == 0 ? 1 : axis == 1 ? 2 : 0;
        int j = axis == 0 ? 2 : axis == 1 ? 0 : 1;
        for (int row = o; row < o + 9; row += 3) {
            double a = m[row + i];
            double b = m[row + j];
            m[row + i] = a * c + b * s;
            m[row + j] = -a * s + b * c;
        }
    }
}

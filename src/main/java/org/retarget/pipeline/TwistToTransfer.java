package org.retarget.pipeline;

import java.util.ArrayList;
import java.util.List;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisSequence;
import org.retarget.skeleton.Skeleton;

/**
 * The turn no distance sees, set to the transfer's (not in the paper): a joint j whose children all
 * lie on one line through it (one child bone: an arm's shoulder and elbow, a leg's hip and knee) may
 * turn about that line, its children's rotations turning back, with every vertex where it was — the
 * stress, whose terms are all distances and positions of vertices, does not change, and the solve
 * leaves that turn wherever its steps carried it (an arm's rotations up to π from the transfer's
 * with the hand in the same place). Each solved row of the output, before the smoothing and the
 * floors blend its rotations with the transfer's (the frame loop goes on from its own angles; a later
 * {@code --steps} stage starts from the turned rows), has for each such joint whose rotation and
 * whose children's are free (three rotation channels and no other variable on it, no position
 * channel on a child, a child without rotation channels only a leaf) its world rotation G_j made exp(φ u) G_j, u the unit world direction of its
 * child bone, with φ the angle that brings it nearest the transfer's world rotation G̃_j: with the
 * quaternions q = G_j, p = G̃_j (⟨q, p⟩ ≥ 0), φ/2 = atan2(⟨u q, p⟩, ⟨q, p⟩). The local rotations of
 * j and of its children follow (R = G_parent⁻¹ G), each written as the Euler triple nearest the
 * transfer's. Every position stays (to rounding).
 */
final class TwistToTransfer {
    /** Below this turn, in radians, a joint is left as it is. */
    private static final double LEAST_TURN = 1e-9;

    private final Skeleton skeleton;
    /** The turned vertices, in order. */
    private final int[] turned;
    /** Per vertex, the child whose bone gives the axis (turned vertices only). */
    private final int[] axisChild;
    /** The vertices whose local rotation is written again (turned, or a turned one's child), in order. */
    private final int[] rewritten;
    /** Per vertex, whether the last {@link #apply} turned it. */
    private final boolean[] moved;
    /** Per vertex, its rotation columns in listed order and each one's axis (0 = x). */
    private final int[][] rotationColumns;
    private final int[][] rotationAxes;
    private final int[][] axes;
    /** The vertices whose world rotation {@link #apply} needs, in order: of the row, the rewritten ones and their ancestors. */
    private final int[] rowWorldVertices;
    /** Of the transfer: the turned ones and their ancestors (and per vertex, whether it is one). */
    private final int[] transferWorldVertices;
    private final boolean[] inTransferWorld;
    /** Per vertex, whether the row's world rotation is the transfer's, bit for bit (set by {@link #apply}). */
    private final boolean[] sameAsTransfer;
    /** World quaternions (w, x, y, z), four per vertex, of the row and of the transfer. */
    private final double[] world;
    private final double[] transferWorld;
    private final double[] local = new double[4];
    private final double[] product = new double[4];
    private final double[] factor = new double[4];
    private final double[] quaternion = new double[4];
    private final double[] axis = new double[3];

    private TwistToTransfer(Skeleton skeleton, boolean[] turned, int[] axisChild) {
        this.skeleton = skeleton;
        int vertices = skeleton.vertexCount();
        this.axisChild = axisChild;
        this.moved = new boolean[vertices];
        this.sameAsTransfer = new boolean[vertices];
        this.rotationColumns = new int[vertices][];
        this.rotationAxes = new int[vertices][];
        this.axes = new int[vertices][];
        for (int v = 0; v < vertices; v++) {
            rotationColumns[v] = DeviationSmoothing.rotationColumns(skeleton, v);
            rotationAxes[v] = new int[rotationColumns[v].length];
            for (int k = 0, i = 0; k < skeleton.channelCount(v); k++) {
                if (skeleton.channel(v, k).isRotation()) {
                    rotationAxes[v][i++] = skeleton.channel(v, k).axis();
                }
            }
        }
        boolean[] rewrite = new boolean[vertices];
        for (int v = 0; v < vertices; v++) {
            if (turned[v]) {
                rewrite[v] = true;
                for (int k = 0; k < skeleton.childCount(v); k++) {
                    rewrite[skeleton.child(v, k)] |= rotationColumns[skeleton.child(v, k)].length > 0;
                }
            }
        }
        for (int v = 0; v < vertices; v++) {
            if (rewrite[v]) {
                AxisSequence order = DeviationSmoothing.order(skeleton, v);
                axes[v] = new int[3];
                for (int k = 0; k < 3; k++) {
                    axes[v][k] = order.name().charAt(k) - 'X';
                }
            }
        }
        this.turned = indices(turned);
        this.rewritten = indices(rewrite);
        this.inTransferWorld = withAncestors(skeleton, turned);
        this.transferWorldVertices = indices(inTransferWorld);
        this.rowWorldVertices = indices(withAncestors(skeleton, rewrite));
        this.world = new double[4 * vertices];
        this.transferWorld = new double[4 * vertices];
    }

    /** The vertices in {@code set}, in order. */
    private static int[] indices(boolean[] set) {
        int n = 0;
        for (boolean b : set) {
            n += b ? 1 : 0;
        }
        int[] list = new int[n];
        for (int v = 0, i = 0; v < set.length; v++) {
            if (set[v]) {
                list[i++] = v;
            }
        }
        return list;
    }

    /** {@code set} and every ancestor of a vertex in it. */
    private static boolean[] withAncestors(Skeleton s, boolean[] set) {
        boolean[] closed = set.clone();
        for (int v = closed.length - 1; v >= 0; v--) {
            if (closed[v] && s.parent(v) >= 0) {
                closed[s.parent(v)] = true;
            }
        }
        return closed;
    }

    /**
     * The joints of {@code target} to turn, of those whose rotation channels are all among the
     * variables {@code columns} not {@code pinned} (as {@link FrameSolver#pinnedVariables}); null
     * where none.
     */
    static TwistToTransfer of(Skeleton target, int[] columns, boolean[] pinned) {
        int n = target.vertexCount();
        boolean[] free = new boolean[n];
        int[] joint = FrameSolver.jointsOf(target, columns);
        int[] freeChannels = new int[n];
        for (int j = 0; j < columns.length; j++) {
            freeChannels[joint[j]] += pinned[j] ? 0 : 1;
        }
        for (int v = 0; v < n; v++) {
            free[v] = DeviationSmoothing.rotationColumns(target, v).length == 3 && DeviationSmoothing.order(target, v) != null
                    && freeChannels[v] == 3;
        }
        boolean[] turned = new boolean[n];
        int[] axisChild = new int[n];
        boolean any = false;
        for (int v = 0; v < n; v++) {
            if (!free[v] || target.childCount(v) == 0) {
                continue;
            }
            List<Integer> bones = new ArrayList<>();
            boolean ok = true;
            for (int k = 0; k < target.childCount(v) && ok; k++) {
                int c = target.child(v, k);
                // a child without rotation channels turns with j: only an End Site (or a leaf) may
                ok = hasNoPosition(target, c) && (DeviationSmoothing.rotationColumns(target, c).length == 0
                        ? target.childCount(c) == 0 : free[c]);
                if (target.boneLength(c) > 0) {
                    bones.add(c);
                }
            }
            if (!ok || bones.isEmpty() || !collinear(target, bones)) {
                continue;
            }
            turned[v] = true;
            axisChild[v] = bones.get(0);
            any = true;
        }
        return any ? new TwistToTransfer(target, turned, axisChild) : null;
    }

    private static boolean hasNoPosition(Skeleton s, int v) {
        for (int k = 0; k < s.channelCount(v); k++) {
            if (!s.channel(v, k).isRotation()) {
                return false;
            }
        }
        return true;
    }

    /**
     * Whether the offsets of {@code bones} point one way from their parent: each one's component
     * across the first's at most 1e-9 of its length.
     */
    private static boolean collinear(Skeleton s, List<Integer> bones) {
        int a = bones.get(0);
        double la = s.boneLength(a);
        for (int b : bones.subList(1, bones.size())) {
            double lb = s.boneLength(b);
            double dot = 0;
            double cross = 0;
            for (int k = 0; k < 3; k++) {
                dot += s.offset(a, k) * s.offset(b, k);
                double c = s.offset(a, (k + 1) % 3) * s.offset(b, (k + 2) % 3) - s.offset(a, (k + 2) % 3) * s.offset(b, (k + 1) % 3);
                cross += c * c;
            }
            if (dot <= 0 || Math.sqrt(cross) > 1e-9 * la * lb) {
                return false;
            }
        }
        return true;
    }

    /** Turns {@code row}'s joints (class comment) toward {@code transferRow}'s rotations, in place. */
    void apply(double[] row, double[] transferRow) {
        for (int v : transferWorldVertices) {
            worldQuaternion(transferRow, v, transferWorld);
        }
        for (int v : rowWorldVertices) {
            int p = skeleton.parent(v);
            sameAsTransfer[v] = inTransferWorld[v] && (p < 0 || sameAsTransfer[p]) && sameRotation(row, transferRow, v);
            if (sameAsTransfer[v]) {
                System.arraycopy(transferWorld, 4 * v, world, 4 * v, 4);
            } else {
                worldQuaternion(row, v, world);
            }
        }
        boolean any = false;
        for (int v : turned) {
            moved[v] = turn(v);
            any |= moved[v];
        }
        if (!any) {
            return;
        }
        for (int v : rewritten) {
            int p = skeleton.parent(v);
            if (!(moved[v] || p >= 0 && moved[p])) {
                continue;
            }
            // local = conj(G_parent) · G_v
            if (p < 0) {
                System.arraycopy(world, 4 * v, local, 0, 4);
            } else {
                factor[0] = world[4 * p];
                factor[1] = -world[4 * p + 1];
                factor[2] = -world[4 * p + 2];
                factor[3] = -world[4 * p + 3];
                DeviationSmoothing.multiply(factor, 0, quaternionOf(world, v), local);
            }
            DeviationSmoothing.writeNearestTriple(local, axes[v], rotationColumns[v], transferRow, row);
        }
    }

    /** Whether vertex v's rotation angles in {@code row} and {@code transferRow} are the same bits. */
    private boolean sameRotation(double[] row, double[] transferRow, int v) {
        for (int c : rotationColumns[v]) {
            if (Double.doubleToRawLongBits(row[c]) != Double.doubleToRawLongBits(transferRow[c])) {
                return false;
            }
        }
        return true;
    }

    /** Turns G_v about its child bone toward the transfer's; whether it turned. */
    private boolean turn(int v) {
        int c = axisChild[v];
        rotate(world, v, skeleton.offset(c, 0), skeleton.offset(c, 1), skeleton.offset(c, 2));
        double norm = Math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        int q = 4 * v;
        double a = 0;
        for (int k = 0; k < 4; k++) {
            a += world[q + k] * transferWorld[q + k];
        }
        // u q with u the pure quaternion (0, u / |u|)
        factor[0] = 0;
        factor[1] = axis[0] / norm;
        factor[2] = axis[1] / norm;
        factor[3] = axis[2] / norm;
        DeviationSmoothing.multiply(factor, 0, quaternionOf(world, v), product);
        double b = 0;
        for (int k = 0; k < 4; k++) {
            b += product[k] * transferWorld[q + k];
        }
        if (a < 0) {
            a = -a;
            b = -b;
        }
        double half = StrictArcs.atan2(b, a);
        if (Math.abs(half) < LEAST_TURN) {
            return false;
        }
        double cos = Math.cos(half);
        double sin = Math.sin(half);
        for (int k = 0; k < 4; k++) {
            world[q + k] = cos * world[q + k] + sin * product[k];
        }
        return true;
    }

    /** Vertex v's quaternion of {@code quaternions}, in a buffer. */
    private double[] quaternionOf(double[] quaternions, int v) {
        System.arraycopy(quaternions, 4 * v, quaternion, 0, 4);
        return quaternion;
    }

    /** Into {@link #axis}: the vector (x, y, z) turned by vertex v's world quaternion. */
    private void rotate(double[] quaternions, int v, double x, double y, double z) {
        double w = quaternions[4 * v];
        double qx = quaternions[4 * v + 1];
        double qy = quaternions[4 * v + 2];
        double qz = quaternions[4 * v + 3];
        // t = 2 q_v × v; v' = v + w t + q_v × t
        double tx = 2 * (qy * z - qz * y);
        double ty = 2 * (qz * x - qx * z);
        double tz = 2 * (qx * y - qy * x);
        axis[0] = x + w * tx + (qy * tz - qz * ty);
        axis[1] = y + w * ty + (qz * tx - qx * tz);
        axis[2] = z + w * tz + (qx * ty - qy * tx);
    }

    /**
     * G_v of {@code row} into {@code into}: its parent's (already there) times the joint's rotation
     * channels in listed order.
     */
    private void worldQuaternion(double[] row, int v, double[] into) {
        int p = skeleton.parent(v);
        if (p < 0) {
            into[4 * v] = 1;
            into[4 * v + 1] = 0;
            into[4 * v + 2] = 0;
            into[4 * v + 3] = 0;
        } else {
            System.arraycopy(into, 4 * p, into, 4 * v, 4);
        }
        int[] columns = rotationColumns[v];
        for (int k = 0; k < columns.length; k++) {
            double half = row[columns[k]] / 2;
            factor[0] = Math.cos(half);
            factor[1] = 0;
            factor[2] = 0;
            factor[3] = 0;
            factor[1 + rotationAxes[v][k]] = Math.sin(half);
            DeviationSmoothing.multiply(into, 4 * v, factor, product);
            System.arraycopy(product, 0, into, 4 * v, 4);
        }
    }
}

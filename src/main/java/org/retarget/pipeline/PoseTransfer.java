package org.retarget.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisReferenceFrame;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisSequence;
import org.apache.commons.geometry.euclidean.threed.rotation.QuaternionRotation;
import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.LUDecomposition;
import org.apache.commons.math3.linear.RealMatrix;
import org.apache.commons.math3.linear.SingularValueDecomposition;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * World-space pose transfer between two rigs (what Rokoko, Auto-Rig Pro and Unreal's FK chains do):
 * every mapped target joint takes its source joint's world rotation, corrected by the rotation
 * between the two rest poses, so that a T-pose character follows an A-pose clip, whatever the
 * joints' local axes and channel orders. The baseline of cross-rig runs and the dgp's start.
 *
 * <p>In posture 0 (all channels zero) every BVH joint's world rotation is the identity, so a rest
 * pose is its offsets. With U the rotation taking the clip's up axis to the character's (the
 * identity when both are y), the world rotation of mapped target joint j with source joint s is
 * <pre>  W_j = U · R_s · Uᵀ · A_j,</pre>
 * where R_s is the source world rotation and the rest alignment A_j is the rotation that best turns
 * the target's rest vectors from j to its <em>mapped children</em> (the mapped vertices whose nearest
 * mapped ancestor is j; through coincident ones to the next) onto U times the source's rest vectors
 * between the corresponding vertices: the least-squares rotation of their directions (Kabsch, by
 * SVD), the shortest arc for a single child. A joint without such vectors (a hand without mapped
 * fingers) takes its mapped parent's A. Unmapped target joints stay at their rest pose relative to
 * their parent (local rotation identity); the mapped joints below them still take their world
 * rotation, so an extra spine joint passes its chain's rotation on unchanged.
 *
 * <p>Channels: a joint's local rotation W_parentᵀ · W_j is written as the Euler triple of its own
 * channel order nearest the previous frame's (no 2π jumps); joints with fewer than three distinct
 * rotation axes keep 0. Non-root position channels take the character's OFFSET. The pelvis goes to
 * U · k · p, with p the source pelvis position and k = 1 ({@link RootTranslation#COPY}) or the
 * hip-height ratio in the clip's own poses ({@link RootTranslation#SCALE}, the default across rigs;
 * see {@link #hipRatio}), about the
 * origin on every axis (the rigs' units usually differ: a clip in centimetres starting 2 m from the
 * origin starts 2 m from it on a character in metres too), set through the position
 * channels of the pelvis or, when it has none, of its nearest ancestor that has them.
 *
 * <p>Same-tree correspondences never come here: there the rest alignment is the identity and this
 * reduces to angle transfer ({@link AngleTransfer}).
 */
public final class PoseTransfer {
    private final Correspondence map;
    private final Skeleton source;
    private final Skeleton target;
    private final double[] up;
    /** A_j per target vertex, row-major 3×3 (identity for unmapped joints, unused). */
    private final double[] alignment;
    private final int sourcePelvis;
    private final int targetPelvis;
    private final int translationJoint;
    /** Per target joint: its rotation channels' order (null without three distinct axes) and columns. */
    private final AxisSequence[] rotationOrder;
    private final int[][] rotationColumns;
    private final boolean scaleRoot;
    private final int sourceUpAxis;
    private final int targetUpAxis;

    private PoseTransfer(Correspondence map, RootTranslation rootTranslation, int sourceUpAxis, int targetUpAxis) {
        this.map = map;
        this.source = map.source();
        this.target = map.target();
        this.up = upRotation(sourceUpAxis, targetUpAxis);
        this.sourcePelvis = pelvisOrRoot(source);
        this.targetPelvis = map.targetOf(sourcePelvis) >= 0 ? map.targetOf(sourcePelvis) : pelvisOrRoot(target);
        this.translationJoint = translationJoint(target, targetPelvis);
        this.alignment = restAlignment();
        this.rotationOrder = new AxisSequence[target.vertexCount()];
        this.rotationColumns = new int[target.vertexCount()][];
        for (int v = 0; v < target.vertexCount(); v++) {
            rotationColumns[v] = DeviationSmoothing.rotationColumns(target, v);
            rotationOrder[v] = rotationColumns[v].length == 3 ? DeviationSmoothing.order(target, v) : null;
        }
        this.scaleRoot = rootTranslation == RootTranslation.SCALE;
        this.sourceUpAxis = sourceUpAxis;
        this.targetUpAxis = targetUpAxis;
    }

    /**
     * Σ over the legs of the tree path length pelvis → foot on the character over the clip's (the
     * fallback of {@link #hipRatio}); {@link Correspondence#sizeRatio()} for rigs without mapped legs.
     */
    static double legRatio(Correspondence map) {
        Skeleton s = map.source();
        Skeleton t = map.target();
        BodyMap sm = BodyMap.of(s);
        int pelvis = sm.pelvis();
        double here = 0;
        double there = 0;
        for (BodyMap.Leg leg : sm.legs()) {
            int foot = leg.foot();
            if (pelvis < 0 || foot < 0 || map.targetOf(pelvis) < 0 || map.targetOf(foot) < 0) {
                continue;
            }
            double a = s.pathLengthDown(pelvis, foot);
            double b = t.pathLengthDown(map.targetOf(pelvis), map.targetOf(foot));
            if (a > 0 && b > 0) {
                there += a;
                here += b;
            }
        }
        return there > 0 && here > 0 ? here / there : map.sizeRatio();
    }

    /**
     * The transfer along {@code map}; the root translation copied or scaled by the leg-length
     * ratio, up axes 0, 1, 2 for x, y, z of the clip and of the character.
     */
    public static PoseTransfer of(Correspondence map, RootTranslation rootTranslation, int sourceUpAxis,
            int targetUpAxis) {
        return new PoseTransfer(map, rootTranslation, sourceUpAxis, targetUpAxis);
    }

    private static int pelvisOrRoot(Skeleton s) {
        int p = BodyMap.of(s).pelvis();
        return p >= 0 ? p : 0;
    }

    /** The pelvis, or its nearest ancestor, that has position channels; −1 if none. */
    private static int translationJoint(Skeleton s, int pelvis) {
        for (int v = pelvis; v >= 0; v = s.parent(v)) {
            for (int k = 0; k < s.channelCount(v); k++) {
                if (!s.channel(v, k).isRotation()) {
                    return v;
                }
            }
        }
        return -1;
    }

    /** The motion on the character: same frame count and frame time. */
    public Motion transfer(Motion motion) {
        if (!Correspondence.sameTree(motion.skeleton(), source)) {
            throw new IllegalArgumentException("the correspondence was made for another clip skeleton");
        }
        int frames = motion.frameCount();
        int width = target.channelCount();
        double[] out = new double[frames * width];
        ForwardKinematics sourceFk = new ForwardKinematics(source);
        ForwardKinematics targetFk = new ForwardKinematics(target);
        double[] sourceRow = new double[source.channelCount()];
        Scratch scratch = new Scratch(target.vertexCount());
        double factor = scaleRoot ? hipRatio(motion, sourceFk, targetFk, scratch) : 1.0;
        double[] previous = new double[width];
        for (int t = 0; t < frames; t++) {
            sourceFk.compute(motion.copyFrame(t, sourceRow));
            int row = t * width;
            rotations(sourceFk.rotations(), out, row, t == 0 ? null : previous, scratch);
            if (translationJoint >= 0) {
                placePelvis(out, row, sourceFk.positions(), targetFk, factor);
            }
            System.arraycopy(out, row, previous, 0, width);
        }
        return Motion.ofOwned(target, motion.frameTimeSeconds(), frames, out);
    }

    /** Work arrays of one transfer. */
    private static final class Scratch {
        final double[] world;
        final double[] local = new double[9];
        final double[] tmp = new double[9];
        final double[] reference = new double[3];

        Scratch(int vertices) {
            world = new double[9 * vertices];
        }
    }

    /**
     * The frame's target row at {@code out[row..]} from the source world rotations {@code rs}: every
     * joint's rotation channels (the triple nearest {@code previous}, or any when null) and non-root
     * position channels (the character's OFFSETs); the translation joint at its OFFSET.
     */
    private void rotations(double[] rs, double[] out, int row, double[] previous, Scratch w) {
        double[] world = w.world;
        double[] local = w.local;
        for (int v = 0; v < target.vertexCount(); v++) {
            int p = target.parent(v);
            int s = map.sourceOf(v);
            if (target.isEndSite(v)) {
                continue;
            }
            if (s >= 0 && !source.isEndSite(s)) {
                // W = U · R_s · Uᵀ · A
                multiply(up, 0, rs, 9 * s, w.tmp, 0);
                multiplyTransposedRight(w.tmp, 0, up, 0, local, 0);
                multiply(local, 0, alignment, 9 * v, world, 9 * v);
            } else if (p >= 0) {
                System.arraycopy(world, 9 * p, world, 9 * v, 9);
            } else {
                identity(world, 9 * v);
            }
            // local = W_pᵀ · W_v
            if (p >= 0) {
                multiplyTransposedLeft(world, 9 * p, world, 9 * v, local, 0);
            } else {
                System.arraycopy(world, 9 * v, local, 0, 9);
            }
            if (!writeRotation(v, local, out, row, previous, w.reference)) {
                // a joint that cannot take the rotation (fewer than three distinct axes) keeps its rest
                // pose relative to its parent: its children are placed against what is written
                if (p >= 0) {
                    System.arraycopy(world, 9 * p, world, 9 * v, 9);
                } else {
                    identity(world, 9 * v);
                }
            }
            int start = target.channelStart(v);
            for (int k = 0; k < target.channelCount(v); k++) {
                Channel c = target.channel(v, k);
                if (!c.isRotation()) {
                    out[row + start + k] = target.offset(v, c.axis());
                }
            }
        }
    }

    /**
     * The scale of the pelvis translation across rigs: {@link RootTranslation#hipRatioInPoses} of
     * the pelvis above the mapped feet, on the character posed like the clip over the clip's own —
     * the hip-height ratio in the clip's poses, whatever the rest poses (LaFAN1 and Rokoko rigs lie
     * down at posture 0); the leg-length ratio {@link #legRatio} where no frame stands (a crawl, a
     * lying clip).
     */
    private double hipRatio(Motion motion, ForwardKinematics sourceFk, ForwardKinematics targetFk, Scratch scratch) {
        double[] row = new double[target.channelCount()];
        double[] sourceRow = new double[source.channelCount()];
        double ratio = RootTranslation.hipRatioInPoses(motion.frameCount(), t -> {
            double[] xs = sourceFk.compute(motion.copyFrame(t, sourceRow)).positions();
            rotations(sourceFk.rotations(), row, 0, null, scratch);
            return new double[][] {xs, targetFk.compute(row).positions()};
        }, sourcePelvis, targetPelvis, RootTranslation.feet(source, map::targetOf), sourceUpAxis, targetUpAxis,
                RootTranslation.legLength(source, sourcePelvis));
        return Double.isNaN(ratio) ? legRatio(map) : ratio;
    }

    private void placePelvis(double[] out, int row, double[] xs, ForwardKinematics fk, double factor) {
        double[] p = new double[3];
        for (int a = 0; a < 3; a++) {
            p[a] = factor * xs[3 * sourcePelvis + a];
        }
        double[] wanted = new double[3];
        for (int a = 0; a < 3; a++) {
            wanted[a] = up[3 * a] * p[0] + up[3 * a + 1] * p[1] + up[3 * a + 2] * p[2];
        }
        double[] frame = new double[target.channelCount()];
        System.arraycopy(out, row, frame, 0, frame.length);
        fk.compute(frame);
        double[] x = fk.positions();
        double[] g = fk.rotations();
        int q = translationJoint;
        int parent = target.parent(q);
        double[] shift = new double[3];
        for (int a = 0; a < 3; a++) {
            shift[a] = wanted[a] - x[3 * targetPelvis + a];
        }
        // the local translation of q moves by W_parentᵀ · shift
        double[] localShift = new double[3];
        for (int a = 0; a < 3; a++) {
            localShift[a] = parent < 0 ? shift[a]
                    : g[9 * parent + a] * shift[0] + g[9 * parent + 3 + a] * shift[1] + g[9 * parent + 6 + a] * shift[2];
        }
        int start = target.channelStart(q);
        for (int k = 0; k < target.channelCount(q); k++) {
            Channel c = target.channel(q, k);
            if (!c.isRotation()) {
                out[row + start + k] += localShift[c.axis()];
            }
        }
    }

    /**
     * Writes the local rotation {@code m} (row-major) into the rotation channels of {@code v};
     * false (nothing written) for a joint without three distinct rotation axes.
     */
    private boolean writeRotation(int v, double[] m, double[] out, int row, double[] previous, double[] reference) {
        AxisSequence order = rotationOrder[v];
        if (order == null) {
            return false;
        }
        int[] columns = rotationColumns[v];
        double[] q = quaternion(m);
        double[] angles = QuaternionRotation.of(q[0], q[1], q[2], q[3])
                .toAxisAngleSequence(AxisReferenceFrame.RELATIVE, order).getAngles();
        for (int k = 0; k < 3; k++) {
            reference[k] = previous == null ? 0 : previous[columns[k]];
        }
        double[] nearest = DeviationSmoothing.nearestTriple(angles, reference);
        for (int k = 0; k < 3; k++) {
            out[row + columns[k]] = nearest[k];
        }
        return true;
    }




    /** The rest alignments A_j of every target joint (see the class comment). */
    private double[] restAlignment() {
        int n = target.vertexCount();
        double[] xs = source.restPositions();
        double[] xt = target.restPositions();
        double scale = Math.max(target.height(), 1e-300);
        double[] a = new double[9 * n];
        boolean[] done = new boolean[n];
        for (int v = 0; v < n; v++) {
            identity(a, 9 * v);
            int s = map.sourceOf(v);
            if (target.isEndSite(v) || s < 0) {
                continue;
            }
            List<double[]> from = new ArrayList<>();
            List<double[]> to = new ArrayList<>();
            collectVectors(v, v, xs, xt, scale, from, to);
            if (!from.isEmpty()) {
                System.arraycopy(bestRotation(from, to), 0, a, 9 * v, 9);
                done[v] = true;
            } else {
                for (int p = target.parent(v); p >= 0; p = target.parent(p)) {
                    if (done[p]) {
                        System.arraycopy(a, 9 * p, a, 9 * v, 9);
                        done[v] = true;
                        break;
                    }
                }
            }
        }
        return a;
    }

    /**
     * The rest vectors from {@code joint} to the mapped vertices below {@code below} whose nearest
     * mapped ancestor is {@code below} (passing through those that coincide with the joint on
     * either rig), target's in {@code from}, U times the source's in {@code to}, both unit.
     */
    private void collectVectors(int joint, int below, double[] xs, double[] xt, double scale, List<double[]> from,
            List<double[]> to) {
        for (int c : mappedChildren(below)) {
            double[] ft = difference(xt, c, joint);
            double[] fs = difference(xs, map.sourceOf(c), map.sourceOf(joint));
            double lt = norm(ft);
            double ls = norm(fs);
            if (lt < 1e-9 * scale || ls < 1e-9 * scale * (source.height() / scale)) {
                if (lt < 1e-9 * scale && ls < 1e-9 * source.height()) {
                    collectVectors(joint, c, xs, xt, scale, from, to);
                }
                continue;
            }
            double[] us = new double[3];
            for (int r = 0; r < 3; r++) {
                us[r] = (up[3 * r] * fs[0] + up[3 * r + 1] * fs[1] + up[3 * r + 2] * fs[2]) / ls;
            }
            from.add(new double[] {ft[0] / lt, ft[1] / lt, ft[2] / lt});
            to.add(us);
        }
    }

    /** The mapped target vertices whose nearest mapped ancestor is {@code v}. */
    private List<Integer> mappedChildren(int v) {
        List<Integer> out = new ArrayList<>();
        for (int k = 0; k < target.childCount(v); k++) {
            int c = target.child(v, k);
            if (map.sourceOf(c) >= 0) {
                out.add(c);
            } else {
                out.addAll(mappedChildren(c));
            }
        }
        return out;
    }

    /**
     * The rotation R (row-major) minimising Σ ‖R·from_i − to_i‖²: the shortest arc for one vector,
     * else Kabsch: R = V · diag(1, 1, det) · Uᵀ from the SVD of H = Σ from_i · to_iᵀ = U S Vᵀ.
     */
    static double[] bestRotation(List<double[]> from, List<double[]> to) {
        double[][] h = new double[3][3];
        for (int i = 0; i < from.size(); i++) {
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++) {
                    h[r][c] += from.get(i)[r] * to.get(i)[c];
                }
            }
        }
        SingularValueDecomposition svd = new SingularValueDecomposition(new Array2DRowRealMatrix(h, false));
        double[] sv = svd.getSingularValues();
        if (from.size() == 1 || sv[1] < 1e-9 * sv[0]) {
            return shortestArc(from.get(0), to.get(0));
        }
        RealMatrix u = svd.getU();
        RealMatrix v = svd.getV();
        RealMatrix r = v.multiply(u.transpose());
        double det = new LUDecomposition(r).getDeterminant();
        if (det < 0) {
            RealMatrix d = new Array2DRowRealMatrix(new double[][] {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}, false);
            r = v.multiply(d).multiply(u.transpose());
        }
        double[] out = new double[9];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                out[3 * i + j] = r.getEntry(i, j);
            }
        }
        return out;
    }

    /** The rotation by the smallest angle taking unit {@code a} to unit {@code b} (row-major). */
    static double[] shortestArc(double[] a, double[] b) {
        double[] axis = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        double sin = norm(axis);
        double cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        if (sin < 1e-15) {
            if (cos > 0) {
                double[] m = new double[9];
                identity(m, 0);
                return m;
            }
            // opposite: half a turn about any axis perpendicular to a
            double[] p = Math.abs(a[0]) < 0.9 ? new double[] {1, 0, 0} : new double[] {0, 1, 0};
            axis = new double[] {a[1] * p[2] - a[2] * p[1], a[2] * p[0] - a[0] * p[2], a[0] * p[1] - a[1] * p[0]};
            sin = 0;
            cos = -1;
            double l = norm(axis);
            for (int i = 0; i < 3; i++) {
                axis[i] /= l;
            }
            return axisAngle(axis, cos, sin);
        }
        for (int i = 0; i < 3; i++) {
            axis[i] /= sin;
        }
        return axisAngle(axis, cos, sin);
    }

    private static double[] axisAngle(double[] k, double cos, double sin) {
        double t = 1 - cos;
        return new double[] {
            cos + k[0] * k[0] * t, k[0] * k[1] * t - k[2] * sin, k[0] * k[2] * t + k[1] * sin,
            k[1] * k[0] * t + k[2] * sin, cos + k[1] * k[1] * t, k[1] * k[2] * t - k[0] * sin,
            k[2] * k[0] * t - k[1] * sin, k[2] * k[1] * t + k[0] * sin, cos + k[2] * k[2] * t};
    }

    /** Positions {@code x} (three per vertex) turned in place by the row-major rotation {@code u}; none when null. */
    static void turn(double[] u, double[] x) {
        if (u == null) {
            return;
        }
        for (int i = 0; i < x.length; i += 3) {
            double a = x[i];
            double b = x[i + 1];
            double c = x[i + 2];
            x[i] = u[0] * a + u[1] * b + u[2] * c;
            x[i + 1] = u[3] * a + u[4] * b + u[5] * c;
            x[i + 2] = u[6] * a + u[7] * b + u[8] * c;
        }
    }

    /** The rotation taking axis {@code from} to axis {@code to} (a quarter turn, or the identity). */
    static double[] upRotation(int from, int to) {
        double[] a = new double[3];
        double[] b = new double[3];
        a[from] = 1;
        b[to] = 1;
        return shortestArc(a, b);
    }

    /** The unit quaternion (w, x, y, z) of rotation matrix {@code m} (row-major; Shepperd's method). */
    static double[] quaternion(double[] m) {
        double trace = m[0] + m[4] + m[8];
        double w;
        double x;
        double y;
        double z;
        if (trace > 0) {
            double s = 2 * Math.sqrt(1 + trace);
            w = s / 4;
            x = (m[7] - m[5]) / s;
            y = (m[2] - m[6]) / s;
            z = (m[3] - m[1]) / s;
        } else if (m[0] > m[4] && m[0] > m[8]) {
            double s = 2 * Math.sqrt(1 + m[0] - m[4] - m[8]);
            w = (m[7] - m[5]) / s;
            x = s / 4;
            y = (m[1] + m[3]) / s;
            z = (m[2] + m[6]) / s;
        } else if (m[4] > m[8]) {
            double s = 2 * Math.sqrt(1 + m[4] - m[0] - m[8]);
            w = (m[2] - m[6]) / s;
            x = (m[1] + m[3]) / s;
            y = s / 4;
            z = (m[5] + m[7]) / s;
        } else {
            double s = 2 * Math.sqrt(1 + m[8] - m[0] - m[4]);
            w = (m[3] - m[1]) / s;
            x = (m[2] + m[6]) / s;
            y = (m[5] + m[7]) / s;
            z = s / 4;
        }
        double l = Math.sqrt(w * w + x * x + y * y + z * z);
        return new double[] {w / l, x / l, y / l, z / l};
    }

    private static double[] difference(double[] x, int a, int b) {
        return new double[] {x[3 * a] - x[3 * b], x[3 * a + 1] - x[3 * b + 1], x[3 * a + 2] - x[3 * b + 2]};
    }

    private static double norm(double[] v) {
        return Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }

    private static void identity(double[] m, int o) {
        for (int i = 0; i < 9; i++) {
            m[o + i] = i % 4 == 0 ? 1 : 0;
        }
    }

    /** out = a · b (row-major 3×3 at the given offsets). */
    static void multiply(double[] a, int ao, double[] b, int bo, double[] out, int oo) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                out[oo + 3 * r + c] = a[ao + 3 * r] * b[bo + c] + a[ao + 3 * r + 1] * b[bo + 3 + c]
                        + a[ao + 3 * r + 2] * b[bo + 6 + c];
            }
        }
    }

    /** out = aᵀ · b. */
    static void multiplyTransposedLeft(double[] a, int ao, double[] b, int bo, double[] out, int oo) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                out[oo + 3 * r + c] = a[ao + r] * b[bo + c] + a[ao + 3 + r] * b[bo + 3 + c] + a[ao + 6 + r] * b[bo + 6 + c];
            }
        }
    }

    /** out = a · bᵀ. */
    static void multiplyTransposedRight(double[] a, int ao, double[] b, int bo, double[] out, int oo) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                out[oo + 3 * r + c] = a[ao + 3 * r] * b[bo + 3 * c] + a[ao + 3 * r + 1] * b[bo + 3 * c + 1]
                        + a[ao + 3 * r + 2] * b[bo + 3 * c + 2];
            }
        }
    }
}

package org.retarget.pipeline;

import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.Skeleton;

/**
 * The terms of a frame that the solve's free variables can change, and the constant value of the
 * others (not in the paper; the same σ_t, summed in two parts). A vertex is <em>moved</em> when it
 * lies strictly below a joint with a free variable; every other vertex stays where the held angles
 * put it, the transfer's position. A pair of two unmoved vertices, or an anchor on one, is then
 * constant in θ: it adds its value at the transfer's positions to σ_t and nothing to the gradient
 * of a free variable (its forces act on no vertex below a free joint). Without held joints only the
 * roots are unmoved (what is left constant: the terms on a root alone).
 *
 * <p>The kept pairs keep their order, so the free variables' gradient is the same bit for bit; σ_t
 * differs by rounding (the constant part is summed on its own). Holds the kept pairs' vertex arrays
 * (shared by every frame, as {@link org.retarget.dgp.DynDgp}'s are, so that the stress cuts them
 * into segments once); not thread-safe.
 */
final class MovingTerms {
    private final boolean[] moved;
    /** The pair arrays the kept pairs were chosen from, and the kept pairs' indices and vertices. */
    private int[] fromA;
    private int[] fromB;
    private int[] kept;
    /** The other pairs' indices, ascending. */
    private int[] unmovedPairs;
    private int[] keptA;
    private int[] keptB;
    private double constant;

    private MovingTerms(boolean[] moved) {
        this.moved = moved;
    }

    /**
     * The split for variables {@code columns} of {@code target} (ascending channel columns), of which
     * those {@code pinned} stay fixed.
     */
    static MovingTerms of(Skeleton target, int[] columns, boolean[] pinned) {
        int n = target.vertexCount();
        boolean[] freeJoint = new boolean[n];
        int[] joint = FrameSolver.jointsOf(target, columns);
        for (int j = 0; j < columns.length; j++) {
            freeJoint[joint[j]] |= !pinned[j];
        }
        return new MovingTerms(below(target, freeJoint));
    }

    /** Per vertex of {@code target}, whether it lies strictly below a joint {@code freeJoint} marks. */
    static boolean[] below(Skeleton target, boolean[] freeJoint) {
        boolean[] moved = new boolean[target.vertexCount()];
        // parents come before their children in a BVH tree
        for (int u = 0; u < moved.length; u++) {
            int p = target.parent(u);
            moved[u] = p >= 0 && (moved[p] || freeJoint[p]);
        }
        return moved;
    }

    /**
     * The terms of {@code terms} with a moved vertex, in their order ({@code terms} itself when every
     * term has one); the others' value at {@code transferPositions} (three per target vertex) is then
     * {@link #constant()}.
     */
    FrameInstance of(FrameInstance terms, double[] transferPositions) {
        if (terms.pairA() != fromA || terms.pairB() != fromB) {
            choosePairs(terms.pairA(), terms.pairB());
        }
        int[] vertex = terms.anchorVertex();
        int anchors = 0;
        for (int u : vertex) {
            anchors += moved[u] ? 1 : 0;
        }
        if (kept.length == terms.pairCount() && anchors == vertex.length) {
            constant = 0;
            return terms;
        }
        double c = constantPairs(terms, transferPositions);
        int[] av = new int[anchors];
        double[] ap = new double[3 * anchors];
        double[] ad = new double[anchors];
        double[] aw = new double[anchors];
        double[] position = terms.anchorPosition();
        double[] distance = terms.anchorTarget();
        double[] weight = terms.anchorPriority();
        int k = 0;
        for (int i = 0; i < vertex.length; i++) {
            if (moved[vertex[i]]) {
                av[k] = vertex[i];
                System.arraycopy(position, 3 * i, ap, 3 * k, 3);
                ad[k] = distance[i];
                aw[k] = weight[i];
                k++;
            } else {
                c += anchorValue(transferPositions, vertex[i], position, 3 * i, distance[i], weight[i]);
            }
        }
        constant = c;
        return new FrameInstance(keptA, keptB, gather(terms.pairTarget()), gather(terms.pairPriority()), av, ap, ad,
                aw);
    }

    /** The value of the terms the last {@link #of(FrameInstance, double[])} left out. */
    double constant() {
        return constant;
    }

    /** Σ π (‖x_a − x_b‖ − δ)² over the pairs of two unmoved vertices, at {@code x}. */
    private double constantPairs(FrameInstance terms, double[] x) {
        final int[] a = terms.pairA();
        final int[] b = terms.pairB();
        final double[] target = terms.pairTarget();
        final double[] priority = terms.pairPriority();
        final int[] constant = unmovedPairs;
        double sum = 0;
        for (int i = 0; i < constant.length; i++) {
            int e = constant[i];
            int u = 3 * a[e];
            int v = 3 * b[e];
            double dx = x[u] - x[v];
            double dy = x[u + 1] - x[v + 1];
            double dz = x[u + 2] - x[v + 2];
            double r = Math.sqrt(dx * dx + dy * dy + dz * dz) - target[e];
            sum += priority[e] * r * r;
        }
        return sum;
    }

    /** w (‖x_u − y‖ − d)² of the anchor on vertex u toward y = {@code y[at…at+3)}. */
    private static double anchorValue(double[] x, int u, double[] y, int at, double d, double w) {
        double rx = x[3 * u] - y[at];
        double ry = x[3 * u + 1] - y[at + 1];
        double rz = x[3 * u + 2] - y[at + 2];
        double d2 = rx * rx + ry * ry + rz * rz;
        if (d == 0) {
            return w * d2;
        }
        double r = Math.sqrt(d2) - d;
        return w * r * r;
    }

    private void choosePairs(int[] a, int[] b) {
        int count = 0;
        for (int e = 0; e < a.length; e++) {
            count += moved[a[e]] || moved[b[e]] ? 1 : 0;
        }
        kept = new int[count];
        keptA = new int[count];
        keptB = new int[count];
        unmovedPairs = new int[a.length - count];
        int k = 0;
        int c = 0;
        for (int e = 0; e < a.length; e++) {
            if (moved[a[e]] || moved[b[e]]) {
                kept[k] = e;
                keptA[k] = a[e];
                keptB[k] = b[e];
                k++;
            } else {
                unmovedPairs[c++] = e;
            }
        }
        fromA = a;
        fromB = b;
    }

    private double[] gather(double[] values) {
        double[] out = new double[kept.length];
        for (int k = 0; k < kept.length; k++) {
            out[k] = values[kept[k]];
        }
        return out;
    }
}

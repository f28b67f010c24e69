package org.retarget.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The contact pairs of a stage ({@link DgpSettings#contactWeight()}; not in the paper): the pairs of
 * the instance between a vertex of one hand (the wrist and below) and a vertex of the other hand or of
 * the head (the head joint and below), weighted up and asked to keep the source's own distance where
 * the source has them close:
 * <pre>  π' = π (1 + K g c_t),   δ' = (r + (1 − r) c_t) d,</pre>
 * d the source's distance at frame t, r = τ̂/τ the pair's path ratio (δ = r d the paper's target),
 * K the weight, g the pair's share ({@link #share(boolean, boolean, int)}: for the n pairs between
 * the pair's two parts, min(1, {@value #FULL_PAIRS}/n) between two hands and
 * min({@value #HEAD_SHARE_CAP}, (36/n)^½) for n &lt; {@value #FULL_PAIRS} between a hand and the head,
 * so that hands with every finger joint, with hundreds of pairs, gain less each and a hand of few
 * vertices at the head more; g = {@value #TOP_SHARE} for the pair of the two parts' top joints, the
 * wrists or a wrist and the head joint, which places one part against the other while the pairs
 * below turn them; at the head, parts of fewer than 9 pairs give those below more than it), and c_t the pair's closeness over
 * time: c(d) = 1 at d ≤ Δ, falling as a cubic smoothstep to 0 at d ≥ {@value #FAR} Δ, then the
 * maximum of c over ±W frames blurred by a Gaussian of σ = W/2
 * ({@link ClipFloor#blurredMaximum(double[], int)}), W = {@value #WINDOW_SECONDS} s in frames. The
 * pairs' target and weight thus rise before the source's hands meet and fall after they part, as
 * smoothly as the source moves. Hands that touch, or a hand at the face, stay so on longer or
 * shorter arms, where the paper's δ asks for the distance scaled by the path through both shoulders
 * (docs/quality.md, "The contact pairs").
 *
 * <p>c_t needs the source's frames up to t + W + 3σ: they are read ahead, a ring of 2(W + 3σ) + 1
 * frames of c per pair, so memory does not grow with the clip. Frames come in order 0, 1, 2, ….
 */
final class ContactTerms {
    /** c(d) is 0 from this multiple of Δ on. */
    static final double FAR = 1.5;
    /**
     * The most pairs between two parts whose every pair gains the full weight K: two hands with n
     * pairs gain K min(1, {@value #FULL_PAIRS}/n) per pair, at most what two hands of six vertices (a
     * CMU hand) gain; a hand and the head with more pairs gain K {@value #FULL_PAIRS}/n, with fewer
     * more ({@link #HEAD_SHARE_CAP}).
     */
    static final int FULL_PAIRS = 36;
    /**
     * The share g of the pair between the top joints of its two parts (the wrists; a wrist and the
     * head joint), whatever the parts' vertex count.
     */
    static final double TOP_SHARE = 2;
    /**
     * The largest share g of a pair between a hand and the head other than the top joints' pair:
     * a part pair of n &lt; {@value #FULL_PAIRS} pairs gains min({@value #HEAD_SHARE_CAP}, (36/n)^½)
     * per pair, n (36/n)^½ = (36 n)^½ in all, between n and 36.
     */
    static final double HEAD_SHARE_CAP = 3;
    /** The half-width W of c's envelope over time, in seconds. */
    static final double WINDOW_SECONDS = 0.2;
    /** W in frames at most (a clip at more than 5,000 frames per second). */
    private static final int MAX_WINDOW = 1000;

    private final DynDgp dgp;
    private final double gain;
    private final double near;
    private final double far;
    /** The instance's contact pairs, their source vertices and their share g of the weight. */
    private final int[] pairs;
    private final double[] share;
    private final int[] sourceA;
    private final int[] sourceB;
    private final Motion source;
    private final ForwardKinematics fk;
    /** The vertices from the roots to the pairs' ends: all the closeness needs of a frame's kinematics. */
    private final int[] path;
    private final double[] row;
    private final int window;
    private final int radius;
    private final double[] gauss;
    /** c(d) of frame f at [f mod ring][pair]; its maximum over ±window at [f mod ring][pair] of {@link #maxima}. */
    private final double[][] closeness;
    private final double[][] maxima;
    /** Per frame of the rings, whether some pair's closeness (or maximum) there is above 0. */
    private final boolean[] anyClose;
    private final boolean[] anyMaximum;
    private int read = -1;
    private int maximised = -1;
    private int next;

    private ContactTerms(DynDgp dgp, Skeleton target, double gain, Motion source, boolean[] held) {
        this.dgp = dgp;
        this.gain = gain;
        this.near = dgp.delta();
        this.far = FAR * dgp.delta();
        this.source = source;
        this.fk = new ForwardKinematics(source.skeleton());
        this.row = new double[source.skeleton().channelCount()];
        // the pairs' vertices are the same on every frame (no frame: no pairs)
        FrameInstance first = dgp.firstFrame(source.frameCount() == 0 ? new double[3 * source.skeleton().vertexCount()]
                : fk.compute(source.copyFrame(0, row)).positions().clone());
        int[] part = parts(target);
        this.pairs = source.frameCount() == 0 ? new int[0]
                : contactPairs(part, moved(target, held), first.pairA(), first.pairB());
        this.sourceA = new int[pairs.length];
        this.sourceB = new int[pairs.length];
        this.share = new double[pairs.length];
        Map<Long, Integer> count = new HashMap<>();
        for (int e : pairs) {
            count.merge(partPair(part, first.pairA()[e], first.pairB()[e]), 1, Integer::sum);
        }
        for (int i = 0; i < pairs.length; i++) {
            // one tree: target vertex v is source vertex v
            sourceA[i] = first.pairA()[pairs[i]];
            sourceB[i] = first.pairB()[pairs[i]];
            share[i] = share(isTop(target, part, sourceA[i]) && isTop(target, part, sourceB[i]),
                    part[sourceA[i]] < 0 || part[sourceB[i]] < 0, count.get(partPair(part, sourceA[i], sourceB[i])));
        }
        int[] ends = java.util.stream.IntStream.concat(Arrays.stream(sourceA), Arrays.stream(sourceB))
                .toArray();
        this.path = ForwardKinematics.pathsTo(source.skeleton(), ends);
        this.window = windowFrames(source.frameTimeSeconds());
        double sigma = window / 2.0;
        this.radius = (int) Math.ceil(3 * sigma);
        this.gauss = new double[2 * radius + 1];
        for (int s = -radius; s <= radius; s++) {
            gauss[s + radius] = radius == 0 ? 1 : Math.exp(-0.5 * s * s / (sigma * sigma));
        }
        int ring = 2 * (window + radius) + 1;
        this.closeness = new double[ring][pairs.length];
        this.maxima = new double[ring][pairs.length];
        this.anyClose = new boolean[ring];
        this.anyMaximum = new boolean[ring];
    }

    /**
     * The contact pairs of {@code dgp} (an instance on one tree, from {@code source}'s skeleton to
     * {@code target}) with weight {@code gain} = K &gt; 0; {@code held} (null: none) the joints that
     * keep the transfer's rotation ({@link EditReach}): a pair none of whose vertices lies below a
     * free joint is left as it is (the solve cannot change it).
     */
    static ContactTerms of(DynDgp dgp, Skeleton target, double gain, Motion source, boolean[] held) {
        if (!(gain > 0)) {
            throw new IllegalArgumentException("contact weight must be > 0, was " + gain);
        }
        return new ContactTerms(dgp, target, gain, source, held);
    }

    /** Per vertex, whether it lies below a joint not {@code held} (null: every non-root vertex). */
    private static boolean[] moved(Skeleton target, boolean[] held) {
        boolean[] free = new boolean[target.vertexCount()];
        for (int v = 0; v < free.length; v++) {
            free[v] = held == null || !held[v];
        }
        return MovingTerms.below(target, free);
    }

    /** Per vertex: 1 + i on hand i (the wrist and below), −1 on the head (the head joint and below), 0 elsewhere. */
    static int[] parts(Skeleton target) {
        BodyMap body = BodyMap.of(target);
        int n = target.vertexCount();
        int[] part = new int[n];
        List<BodyMap.Arm> arms = body.arms();
        for (int i = 0; i < arms.size(); i++) {
            if (arms.get(i).hand() >= 0) {
                part[arms.get(i).hand()] = 1 + i;
            }
        }
        if (body.head() >= 0) {
            part[body.head()] = -1;
        }
        // parents come before their children in a BVH tree
        for (int v = 0; v < n; v++) {
            int p = target.parent(v);
            if (part[v] == 0 && p >= 0) {
                part[v] = part[p];
            }
        }
        return part;
    }

    /** W in frames at the frame time {@code frameTime} (0 for a frame time of 0). */
    static int windowFrames(double frameTime) {
        return frameTime > 0 ? (int) Math.min(MAX_WINDOW, Math.round(WINDOW_SECONDS / frameTime)) : 0;
    }

    /** Whether vertices of the parts {@code pa} and {@code pb} ({@link #parts}) are one hand and the other hand or the head. */
    static boolean betweenParts(int pa, int pb) {
        return pa != pb && pa != 0 && pb != 0 && (pa > 0 || pb > 0);
    }

    /** The pairs (a[e], b[e]) from one hand to the other or to the head with a {@code moved} vertex. */
    static int[] contactPairs(int[] part, boolean[] moved, int[] a, int[] b) {
        List<Integer> kept = new ArrayList<>();
        for (int e = 0; e < a.length; e++) {
            if (betweenParts(part[a[e]], part[b[e]]) && (moved[a[e]] || moved[b[e]])) {
                kept.add(e);
            }
        }
        return kept.stream().mapToInt(Integer::intValue).toArray();
    }

    /** Whether vertex v is the top joint of its part ({@link #parts}): its parent lies in another. */
    private static boolean isTop(Skeleton s, int[] part, int v) {
        return s.parent(v) < 0 || part[s.parent(v)] != part[v];
    }

    /** The unordered pair of parts of vertices u and v, as one key. */
    private static long partPair(int[] part, int u, int v) {
        int a = Math.min(part[u], part[v]);
        int b = Math.max(part[u], part[v]);
        return ((long) a << 32) ^ (b & 0xffffffffL);
    }

    /**
     * The share g of a contact pair, of the parts' top joints ({@code top}) or not, between a hand and
     * the head ({@code atHead}) or the two hands, whose two parts have {@code n} pairs: {@value #TOP_SHARE}
     * for the top joints' pair; else min(1, 36/n) between the hands and, at the head,
     * min({@value #HEAD_SHARE_CAP}, (36/n)^½) for n &lt; 36 (36/n from 36 pairs on).
     */
    static double share(boolean top, boolean atHead, int n) {
        if (top) {
            return TOP_SHARE;
        }
        double even = FULL_PAIRS / (double) n;
        return atHead && even > 1 ? Math.min(HEAD_SHARE_CAP, Math.sqrt(even)) : Math.min(1, even);
    }

    /** The share g of pair i of {@link #pairs()}. */
    double share(int i) {
        return share[i];
    }

    /** The instance's pairs that are contact pairs (a copy). */
    int[] pairs() {
        return pairs.clone();
    }

    /** c(d): 1 at d ≤ Δ, 0 at d ≥ {@value #FAR} Δ, a cubic smoothstep between. */
    double closeness(double d) {
        return closeness(d, near);
    }

    /** c(d) of Δ = {@code delta}: 1 at d ≤ Δ, 0 at d ≥ {@value #FAR} Δ, a cubic smoothstep between. */
    static double closeness(double d, double delta) {
        double far = FAR * delta;
        if (d <= delta) {
            return 1;
        }
        if (d >= far) {
            return 0;
        }
        double s = (far - d) / (far - delta);
        return s * s * (3 - 2 * s);
    }

    /**
     * {@code terms}, the instance of frame {@code t} (t = 0, 1, … in order), with the contact pairs'
     * priorities and targets as the class comment says; {@code terms} itself when it has none.
     */
    FrameInstance applyTo(FrameInstance terms, int t) {
        if (!advance(t)) {
            // no pair, or every blurred maximum is 0: the instance as it is
            return terms;
        }
        return blended(terms, t, source.frameCount() - 1);
    }

    /** Frame {@code t} passed without terms ({@link #applyTo}'s order kept, its envelope moved on). */
    void skip(int t) {
        advance(t);
    }

    /** Moves the envelope to frame {@code t} (the next in order); whether some pair's blurred maximum there is above 0. */
    private boolean advance(int t) {
        if (t != next) {
            throw new IllegalStateException("frame " + t + " out of order, expected " + next);
        }
        next++;
        if (pairs.length == 0) {
            return false;
        }
        int last = source.frameCount() - 1;
        while (read < Math.min(last, t + window + radius)) {
            read++;
            readCloseness(read);
        }
        while (maximised < Math.min(last, t + radius)) {
            maximised++;
            maximise(maximised, last);
        }
        return anyMaximumWithin(Math.max(0, t - radius), Math.min(last, t + radius));
    }

    /** The closeness c(d) of every contact pair on source frame {@code f}, and whether any is above 0. */
    private void readCloseness(int f) {
        double[] x = fk.compute(source.copyFrame(f, row), path).positions();
        double[] c = closeness[f % closeness.length];
        boolean any = false;
        for (int i = 0; i < pairs.length; i++) {
            c[i] = closeness(ForwardKinematics.distance(x, sourceA[i], sourceB[i]));
            any |= c[i] > 0;
        }
        anyClose[f % anyClose.length] = any;
    }

    /** Each pair's largest closeness within the window around frame {@code f}, and whether any is above 0. */
    private void maximise(int f, int last) {
        double[] m = maxima[f % maxima.length];
        Arrays.fill(m, 0);
        // frames where no pair is close leave every maximum at 0
        boolean any = false;
        for (int s = Math.max(0, f - window); s <= Math.min(last, f + window); s++) {
            if (anyClose[s % anyClose.length]) {
                any = true;
                raise(m, closeness[s % closeness.length]);
            }
        }
        anyMaximum[f % anyMaximum.length] = any;
    }

    private static void raise(double[] maxima, double[] c) {
        for (int i = 0; i < maxima.length; i++) {
            maxima[i] = Math.max(maxima[i], c[i]);
        }
    }

    /** {@code terms} with each pair's target and priority moved by its Gaussian-blurred maximum at frame t. */
    private FrameInstance blended(FrameInstance terms, int t, int last) {
        double[] target = terms.pairTarget().clone();
        double[] priority = terms.pairPriority().clone();
        for (int i = 0; i < pairs.length; i++) {
            double c = blurredMaximum(i, t, last);
            if (c > 0) {
                int e = pairs[i];
                double r = dgp.pathRatio(e);
                double d = r > 0 ? target[e] / r : 0;
                priority[e] *= 1 + gain * share[i] * c;
                target[e] = (r + (1 - r) * c) * d;
            }
        }
        return terms.withPairs(target, priority);
    }

    private double blurredMaximum(int i, int t, int last) {
        double sum = 0;
        double weight = 0;
        for (int s = Math.max(0, t - radius); s <= Math.min(last, t + radius); s++) {
            double w = gauss[s - t + radius];
            sum += w * maxima[s % maxima.length][i];
            weight += w;
        }
        return sum / weight;
    }

    private boolean anyMaximumWithin(int from, int to) {
        for (int s = from; s <= to; s++) {
            if (anyMaximum[s % anyMaximum.length]) {
                return true;
            }
        }
        return false;
    }
}

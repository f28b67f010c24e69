package org.retarget.dgp;

import java.util.Arrays;
import java.util.stream.IntStream;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.MorphologyException;
import org.retarget.skeleton.Skeleton;
import org.retarget.skeleton.TreeDistances;

/**
 * The dynDGP instance of Section IV between a source morphology χ and a target χ̂, handed out one
 * frame at a time so that memory does not grow with pairs × frames.
 *
 * <p>On one tree ({@link #of}) the vertices are all joints and End Sites (but those above the joint
 * that carries the translation, {@link #of(Skeleton, Skeleton, int, double, InterFrame, double)}); across two rigs
 * ({@link #across}) they are the mapped vertex pairs, and tree paths are those of the reduced tree
 * (see there), τ and τ̂ the path lengths on each rig's own tree. For every pair {u, v} in one tree with τ_uv > 0 (pairs
 * joined only by zero-length OFFSETs are skipped: their source distance is 0 on every frame and the
 * ratio below is undefined):
 * <ul>
 * <li>the intra-frame target (the δ function of Section IV for q = t, read as the normalised
 *     distance of the paper's refs [3], [17]; the printed τ̂_uv·‖…‖ has units of length²)
 *     <pre>  δ_uv^t = (τ̂_uv / τ_uv) · ‖x_u^t − x_v^t‖,</pre>
 *     which is exactly the new bone length for a bone;</li>
 * <li>the priority (the π function of Section IV)
 *     <pre>  π = 1 if u = p(v) or v = p(u) or I(u, v, t) &lt; Δ,  otherwise (P_max − |P_uv| + 2) / P_max,</pre>
 *     with |P_uv| the path's vertex count and P_max the diameter of G in edges (the paper says
 *     "of the graph H", a typo), so priorities run from 1 down to 1/P_max;</li>
 * <li>the interaction distance (ref. [15]; its formula is not in the paper) — the distance at
 *     closest approach if the current relative motion continues — {@link #interactionDistance}.</li>
 * </ul>
 * and, from frame 2 on, one inter-frame term of priority 1 (or {@link #withAnchorWeight}) per vertex whose position depends on the
 * angles (τ_{root,u} > 0), in the form chosen by {@link InterFrame}.
 *
 * <p>Positions passed in are world positions, three per vertex, as
 * {@link org.retarget.skeleton.ForwardKinematics#positions()} gives them. Immutable; the frame
 * methods allocate the arrays of the instance they return.
 */
public final class DynDgp {
    private final Skeleton source;
    private final Skeleton target;
    /** The mapped vertex pairs: source and target vertex of pair i, in ascending source order. */
    private final int[] pairSource;
    private final int[] pairTarget;
    /** Sample poses of the source and the same poses on the target, for the pair ratios (null: τ̂/τ). */
    private final double[][] sampleSource;
    private final double[][] sampleTarget;
    private final double delta;
    private final InterFrame interFrame;
    private final double horizonFrames;
    private final double anchorWeight;
    private final int diameterEdges;
    /** Kept pairs (τ > 0): source vertices, for the distances of the source motion; never changed. */
    private final int[] sourceA;
    private final int[] sourceB;
    /** The same pairs' target vertices, shared by every frame's instance; never changed. */
    private final int[] pairA;
    private final int[] pairB;
    private final double[] ratio;
    private final double[] basePriority;
    private final boolean[] bone;
    /** Inter-frame terms: source and target vertex, their tree root's, the lever ratio; shared, never changed. */
    private final int[] anchorSource;
    private final int[] anchorRootSource;
    private final int[] anchorVertex;
    private final int[] anchorRoot;
    private final double[] leverRatio;
    private final double[] anchorPriority;
    private final double[] zeroTargets;

    private DynDgp(Skeleton source, Skeleton target, int[] pairSource, int[] pairTarget, double[][] sampleSource,
            double[][] sampleTarget, double delta, InterFrame interFrame, double horizonFrames, double anchorWeight) {
        if (!(delta >= 0)) {
            throw new IllegalArgumentException("delta must be >= 0, was " + delta);
        }
        if (!(horizonFrames > 0)) {
            throw new IllegalArgumentException("interaction horizon must be > 0 frames, was " + horizonFrames);
        }
        if (!(anchorWeight > 0) || Double.isInfinite(anchorWeight)) {
            throw new IllegalArgumentException("anchor weight must be > 0, was " + anchorWeight);
        }
        this.anchorWeight = anchorWeight;
        this.source = source;
        this.target = target;
        this.pairSource = pairSource;
        this.pairTarget = pairTarget;
        this.sampleSource = sampleSource;
        this.sampleTarget = sampleTarget;
        this.delta = delta;
        this.interFrame = interFrame;
        this.horizonFrames = horizonFrames;
        int count = pairSource.length;
        // the reduced tree: pair i's parent is the pair of its nearest mapped ancestor (the same on both
        // trees for a tree-consistent correspondence); its edge is the tree path between the two
        int[] reducedParent = new int[count];
        double[] edgeSource = new double[count];
        double[] edgeTarget = new double[count];
        reducedTree(reducedParent, edgeSource, edgeTarget);
        TreeDistances reducedSource = TreeDistances.of(reducedParent, edgeSource);
        TreeDistances reducedTarget = reducedSource.withLengths(edgeTarget);
        this.diameterEdges = reducedSource.diameterEdges();
        KeptPairs kept = new KeptPairs(pairsWithin(count));
        for (int u = 0; u < count; u++) {
            keepPairsOf(u, reducedSource, reducedTarget, kept);
        }
        this.sourceA = Arrays.copyOf(kept.sourceA, kept.size);
        this.sourceB = Arrays.copyOf(kept.sourceB, kept.size);
        this.pairA = Arrays.copyOf(kept.targetA, kept.size);
        this.pairB = Arrays.copyOf(kept.targetB, kept.size);
        this.ratio = Arrays.copyOf(kept.ratio, kept.size);
        this.basePriority = Arrays.copyOf(kept.priority, kept.size);
        this.bone = Arrays.copyOf(kept.bone, kept.size);

        int[] as = new int[count];
        int[] ars = new int[count];
        int[] av = new int[count];
        int[] ar = new int[count];
        double[] lever = new double[count];
        int anchors = 0;
        for (int i = 0; i < count; i++) {
            if (reducedSource.rootDistance(i) > 0) {
                anchor(i, reducedSource, reducedTarget, anchors, as, ars, av, ar, lever);
                anchors++;
            }
        }
        this.anchorSource = Arrays.copyOf(as, anchors);
        this.anchorRootSource = Arrays.copyOf(ars, anchors);
        this.anchorVertex = Arrays.copyOf(av, anchors);
        this.anchorRoot = Arrays.copyOf(ar, anchors);
        this.leverRatio = Arrays.copyOf(lever, anchors);
        this.anchorPriority = new double[anchors];
        Arrays.fill(anchorPriority, anchorWeight);
        this.zeroTargets = new double[anchors];
    }

    /**
     * The reduced tree of the pairs: each pair's parent pair (−1 for a root) and the path lengths of
     * its edge on the source and on the target tree.
     */
    private void reducedTree(int[] reducedParent, double[] edgeSource, double[] edgeTarget) {
        int count = pairSource.length;
        int[] pairOfSource = new int[source.vertexCount()];
        int[] pairOfTarget = new int[target.vertexCount()];
        Arrays.fill(pairOfSource, -1);
        Arrays.fill(pairOfTarget, -1);
        for (int i = 0; i < count; i++) {
            pairOfSource[pairSource[i]] = i;
            pairOfTarget[pairTarget[i]] = i;
        }
        for (int i = 0; i < count; i++) {
            int ps = nearestMapped(source, pairSource[i], pairOfSource);
            int pt = nearestMapped(target, pairTarget[i], pairOfTarget);
            int parentPair = ps < 0 ? -1 : pairOfSource[ps];
            if (parentPair != (pt < 0 ? -1 : pairOfTarget[pt])) {
                throw new IllegalArgumentException("the vertex pairs are not tree-consistent at "
                        + source.name(pairSource[i]) + " / " + target.name(pairTarget[i]));
            }
            reducedParent[i] = parentPair;
            edgeSource[i] = parentPair < 0 ? 0 : source.pathLengthDown(ps, pairSource[i]);
            edgeTarget[i] = parentPair < 0 ? 0 : target.pathLengthDown(pt, pairTarget[i]);
        }
    }

    /** The kept pairs (τ > 0): their source and target vertices, ratio, priority and bone flag, in order. */
    private static final class KeptPairs {
        final int[] sourceA;
        final int[] sourceB;
        final int[] targetA;
        final int[] targetB;
        final double[] ratio;
        final double[] priority;
        final boolean[] bone;
        int size;

        KeptPairs(int capacity) {
            sourceA = new int[capacity];
            sourceB = new int[capacity];
            targetA = new int[capacity];
            targetB = new int[capacity];
            ratio = new double[capacity];
            priority = new double[capacity];
            bone = new boolean[capacity];
        }
    }

    /** Keeps the pairs {u, v} with v &gt; u (pair indices) that are in one tree and have τ_uv &gt; 0. */
    private void keepPairsOf(int u, TreeDistances reducedSource, TreeDistances reducedTarget, KeptPairs kept) {
        for (int v = u + 1; v < pairSource.length; v++) {
            keepPair(u, v, reducedSource, reducedTarget, kept);
        }
    }

    private void keepPair(int u, int v, TreeDistances reducedSource, TreeDistances reducedTarget, KeptPairs kept) {
        int lca = reducedSource.lowestCommonAncestor(u, v);
        if (lca < 0) {
            return; // another tree of the forest
        }
        double tau = reducedSource.pathLength(u, v) - branchCorrection(u, v, lca, source, pairSource);
        if (!(tau > 0)) {
            return;
        }
        double tauTarget = reducedTarget.pathLength(u, v) - branchCorrection(u, v, lca, target, pairTarget);
        int k = kept.size++;
        kept.sourceA[k] = pairSource[u];
        kept.sourceB[k] = pairSource[v];
        kept.targetA[k] = pairTarget[u];
        kept.targetB[k] = pairTarget[v];
        kept.ratio[k] = tauTarget / tau;
        if (sampleSource != null) {
            kept.ratio[k] = sampledRatio(kept.sourceA[k], kept.sourceB[k], kept.targetA[k], kept.targetB[k], tau,
                    tauTarget, kept.ratio[k]);
        }
        int edges = reducedSource.edges(u, v);
        kept.bone[k] = edges == 1;
        kept.priority[k] = kept.bone[k] ? 1.0 : pathPriority(edges + 1, diameterEdges);
    }

    /** Inter-frame term {@code k}: pair i's vertices and its tree root's, the lever ratio of its root distances. */
    private void anchor(int i, TreeDistances reducedSource, TreeDistances reducedTarget, int k, int[] as, int[] ars,
            int[] av, int[] ar, double[] lever) {
        double rootSource = reducedSource.rootDistance(i);
        double rootTarget = reducedTarget.rootDistance(i);
        int root = reducedSource.root(i);
        as[k] = pairSource[i];
        ars[k] = pairSource[root];
        av[k] = pairTarget[i];
        ar[k] = pairTarget[root];
        lever[k] = rootTarget / rootSource;
        if (sampleSource != null) {
            // the same ratio as the pair (root, u): intra and inter-frame terms ask one size
            lever[k] = sampledRatio(ars[k], as[k], ar[k], av[k], rootSource, rootTarget, lever[k]);
        }
    }

    /** Below this fraction of its path length a pair's distance in a sample pose is too short to give a ratio. */
    static final double SAMPLE_RATIO_MIN = 0.05;

    /**
     * The median over the sample poses of ‖x̂_a − x̂_b‖ / ‖x_a − x_b‖, over the samples where both
     * distances are at least {@link #SAMPLE_RATIO_MIN} of their path length; {@code pathRatio} when
     * none is.
     */
    private double sampledRatio(int sa, int sb, int ta, int tb, double tau, double tauTarget, double pathRatio) {
        double[] ratios = new double[sampleSource.length];
        int k = 0;
        for (int i = 0; i < sampleSource.length; i++) {
            double ds = ForwardKinematics.distance(sampleSource[i], sa, sb);
            double dt = ForwardKinematics.distance(sampleTarget[i], ta, tb);
            if (ds >= SAMPLE_RATIO_MIN * tau && dt >= SAMPLE_RATIO_MIN * tauTarget) {
                ratios[k++] = dt / ds;
            }
        }
        if (k == 0) {
            return pathRatio;
        }
        Arrays.sort(ratios, 0, k);
        return k % 2 == 1 ? ratios[k / 2] : 0.5 * (ratios[k / 2 - 1] + ratios[k / 2]);
    }


    /**
     * The most vertex pairs an instance holds: {@value} (the pairs of 3,162 vertices). Each kept pair
     * costs its four vertex indices, ratio, priority and flag here and a few doubles in every frame's
     * instance and in the solver.
     */
    public static final long MAX_PAIRS = 5_000_000;

    /** n(n−1)/2, the pairs of {@code vertices} vertices, if at most {@link #MAX_PAIRS}. */
    private static int pairsWithin(int vertices) {
        long pairs = (long) vertices * (vertices - 1) / 2;
        if (pairs > MAX_PAIRS) {
            throw new MorphologyException("the skeleton has " + vertices + " vertices (joints and End Sites), "
                    + pairs + " pairs; the distance-based method holds at most " + MAX_PAIRS + " pairs (3,162"
                    + " vertices): use the angle transfer");
        }
        return (int) pairs;
    }

    /** The nearest proper ancestor of {@code v} that is in a pair, or −1. */
    private static int nearestMapped(Skeleton s, int v, int[] pairOf) {
        for (int p = s.parent(v); p >= 0; p = s.parent(p)) {
            if (pairOf[p] >= 0) {
                return p;
            }
        }
        return -1;
    }

    /**
     * What the reduced path between pairs u and v counts twice: where the true lowest common ancestor of
     * its two vertices is not itself mapped, the stretch from it up to the reduced one, on each side
     * (0 on one tree and whenever the branch point is mapped).
     */
    private static double branchCorrection(int u, int v, int reducedLcaPair, Skeleton s, int[] vertexOfPair) {
        int lca = s.lowestCommonAncestor(vertexOfPair[u], vertexOfPair[v]);
        int reducedLca = vertexOfPair[reducedLcaPair];
        if (lca < 0 || lca == reducedLca) {
            return 0;
        }
        return 2 * s.pathLengthDown(reducedLca, lca);
    }

    /**
     * The instance across two rigs: its vertices are the pairs of {@code map} (source vertex ↔ target
     * vertex); for a pair of pairs the target distance is the source distance times τ̂/τ, the ratio of
     * tree path lengths between the corresponding vertices on each tree; priorities and path counts
     * are those of the <em>reduced</em> tree, in which a pair's parent is the pair of its nearest
     * mapped ancestor (for one tree, the tree itself). Positions passed in are the source's (source
     * vertex indices) and the target's (target vertex indices); the instances handed out name target
     * vertices.
     */
    public static DynDgp across(Correspondence map, double delta, InterFrame interFrame,
            double horizonFrames) {
        return new DynDgp(map.source(), map.target(), map.pairSources(), map.pairTargets(), null, null, delta,
                interFrame, horizonFrames, 1.0);
    }

    /**
     * {@link #across(Correspondence, double, InterFrame, double)} with each pair's ratio taken from
     * poses both bodies share instead of the tree paths:
     * <pre>  δ_uv^t = median_i (‖x̂_u − x̂_v‖ / ‖x_u − x_v‖)_{pose i} · ‖x_u^t − x_v^t‖,</pre>
     * where {@code sampleSource[i]} are source poses (world positions, three per source vertex) and
     * {@code sampleTarget[i]} the same poses on the target (their rest-aligned transfer). For a bone,
     * and any chain that keeps its shape, this is τ̂/τ again; where the rigs' geometry differs
     * (clavicles angled otherwise, hips set wider) it is the ratio the two bodies really have in the
     * clip's own poses, so δ does not ask the solver to bend one rig into the other's shape. Samples
     * where a pair's distance is under {@value #SAMPLE_RATIO_MIN} of its path (folded, touching) give
     * no ratio; a pair with none keeps τ̂/τ. The arrays are not copied.
     */
    public static DynDgp across(Correspondence map, double[][] sampleSource, double[][] sampleTarget, double delta,
            InterFrame interFrame, double horizonFrames) {
        if (sampleSource.length != sampleTarget.length) {
            throw new IllegalArgumentException("expected as many target as source samples, was "
                    + sampleTarget.length + " and " + sampleSource.length);
        }
        return new DynDgp(map.source(), map.target(), map.pairSources(), map.pairTargets(), sampleSource,
                sampleTarget, delta, interFrame, horizonFrames, 1.0);
    }

    /**
     * The instance from {@code source} to {@code target} (same topology).
     *
     * @param delta the interaction threshold Δ in file units (METHOD.md: 0.1 × height by default)
     * @param interFrame the form of the inter-frame terms
     * @param horizonFrames the interaction distance looks at most this many frames ahead
     *     ({@code Double.POSITIVE_INFINITY}: the closest approach however far ahead)
     */
    public static DynDgp of(Skeleton source, Skeleton target, double delta, InterFrame interFrame,
            double horizonFrames) {
        return of(source, target, 0, delta, interFrame, horizonFrames);
    }

    /**
     * {@link #of(Skeleton, Skeleton, double, InterFrame, double)} on the vertices that move with the
     * body carried by {@code bodyRoot}, the joint whose position channels carry the clip's
     * translation: every vertex but {@code bodyRoot}'s proper ancestors. Those (a still
     * {@code joint_Root} on the floor above a translated {@code Hips}) only place the clip in the
     * world, the role of METHOD.md's fictive root v0: their distances to the body are where the actor
     * stands, not its shape, and τ̂/τ over the OFFSET the translation replaces means nothing. With
     * {@code bodyRoot} a root this is the whole tree.
     */
    public static DynDgp of(Skeleton source, Skeleton target, int bodyRoot, double delta, InterFrame interFrame,
            double horizonFrames) {
        if (!source.sameTopology(target)) {
            throw new IllegalArgumentException("source and target skeletons differ in joints or channels");
        }
        int[] body = bodyVertices(source, bodyRoot);
        return new DynDgp(source, target, body, body.clone(), null, null, delta, interFrame, horizonFrames, 1.0);
    }

    /** Every vertex of {@code s} but the proper ancestors of {@code bodyRoot}, ascending. */
    private static int[] bodyVertices(Skeleton s, int bodyRoot) {
        return IntStream.range(0, s.vertexCount()).filter(v -> !s.tree().isAncestor(v, bodyRoot)).toArray();
    }

    /** {@link #of(Skeleton, Skeleton, double, InterFrame, double)} with an unbounded horizon. */
    public static DynDgp of(Skeleton source, Skeleton target, double delta, InterFrame interFrame) {
        return of(source, target, delta, interFrame, Double.POSITIVE_INFINITY);
    }

    /**
     * This instance with every inter-frame term weighted {@code weight} instead of the paper's
     * priority 1. The inter-frame terms are what carries temporal coherence, and there are far fewer
     * of them than intra-frame pairs (34 against 685 on a CMU skeleton): at weight 1 they are ~1e-3
     * of the stress, below the resolution of the relative stop. See {@link #balancedAnchorWeight()}
     * for a weight derived from the instance.
     */
    public DynDgp withAnchorWeight(double weight) {
        return new DynDgp(source, target, pairSource, pairTarget, sampleSource, sampleTarget, delta, interFrame,
                horizonFrames, weight);
    }

    /**
     * This instance with the interaction distance looking at most {@code frames} ahead (the same
     * instance when it already does): the pairs, their ratios and the inter-frame terms shared.
     */
    public DynDgp withInteractionHorizon(double frames) {
        return frames == horizonFrames ? this : new DynDgp(this, frames);
    }

    /** {@code other} with another horizon, its arrays shared (none is ever changed). */
    private DynDgp(DynDgp other, double horizonFrames) {
        if (!(horizonFrames > 0)) {
            throw new IllegalArgumentException("interaction horizon must be > 0 frames, was " + horizonFrames);
        }
        this.source = other.source;
        this.target = other.target;
        this.pairSource = other.pairSource;
        this.pairTarget = other.pairTarget;
        this.sampleSource = other.sampleSource;
        this.sampleTarget = other.sampleTarget;
        this.delta = other.delta;
        this.interFrame = other.interFrame;
        this.horizonFrames = horizonFrames;
        this.anchorWeight = other.anchorWeight;
        this.diameterEdges = other.diameterEdges;
        this.sourceA = other.sourceA;
        this.sourceB = other.sourceB;
        this.pairA = other.pairA;
        this.pairB = other.pairB;
        this.ratio = other.ratio;
        this.basePriority = other.basePriority;
        this.bone = other.bone;
        this.anchorSource = other.anchorSource;
        this.anchorRootSource = other.anchorRootSource;
        this.anchorVertex = other.anchorVertex;
        this.anchorRoot = other.anchorRoot;
        this.leverRatio = other.leverRatio;
        this.anchorPriority = other.anchorPriority;
        this.zeroTargets = other.zeroTargets;
    }

    /**
     * The weight that gives the inter-frame group the intra-frame group's total path priority:
     * Σ_e π_path(e) / (number of inter-frame terms); 1 without inter-frame terms.
     */
    public double balancedAnchorWeight() {
        double sum = 0;
        for (double p : basePriority) {
            sum += p;
        }
        return anchorVertex.length == 0 ? 1.0 : sum / anchorVertex.length;
    }

    /** The weight of every inter-frame term (the paper: 1). */
    public double anchorWeight() {
        return anchorWeight;
    }

    /** The path priority (P_max − |P| + 2) / P_max of Section IV; 1 for a bone (|P| = 2). */
    public static double pathPriority(int pathVertexCount, int diameterEdges) {
        return diameterEdges == 0 ? 1.0 : (diameterEdges - pathVertexCount + 2) / (double) diameterEdges;
    }

    /**
     * The interaction distance I(u, v, t): with r = x_u^t − x_v^t and
     * w = (x_u^t − x_u^{t−1}) − (x_v^t − x_v^{t−1}) the relative motion over the last frame,
     * <pre>  s* = min(H, max(0, −⟨r, w⟩ / ‖w‖²))  (0 when w = 0),   I = ‖r + s*·w‖,</pre>
     * the distance at closest approach within H frames if the relative motion continues.
     * Symmetric in u and v, never above the current distance, 0 on a collision course.
     */
    public static double interactionDistance(double rx, double ry, double rz, double wx, double wy, double wz,
            double horizonFrames) {
        double ww = wx * wx + wy * wy + wz * wz;
        double s = 0;
        if (ww > 0) {
            s = Math.min(horizonFrames, Math.max(0, -(rx * wx + ry * wy + rz * wz) / ww));
        }
        double x = rx + s * wx;
        double y = ry + s * wy;
        double z = rz + s * wz;
        return Math.sqrt(x * x + y * y + z * z);
    }

    public Skeleton source() {
        return source;
    }

    public Skeleton target() {
        return target;
    }

    /** Δ in file units. */
    public double delta() {
        return delta;
    }

    public InterFrame interFrame() {
        return interFrame;
    }

    /** P_max, the diameter of G in edges. */
    public int diameterEdges() {
        return diameterEdges;
    }

    /** The target vertices of the mapped pairs (on one tree: all), ascending in source order; a copy. */
    public int[] targetVertices() {
        return pairTarget.clone();
    }

    /** Number of intra-frame pairs (τ > 0) per frame. */
    public int pairCount() {
        return pairA.length;
    }

    /** Number of inter-frame terms per frame from the second on. */
    public int anchorCount() {
        return anchorVertex.length;
    }

    /** τ̂_uv / τ_uv of intra-frame pair {@code e}. */
    public double pathRatio(int e) {
        return ratio[e];
    }

    /** The lever-arm ratio τ̂_{root,u} / τ_{root,u} of inter-frame term {@code k}. */
    public double leverRatio(int k) {
        return leverRatio[k];
    }

    /**
     * The terms of the first frame: intra-frame pairs only, with I computed for w = 0 (I equals the
     * current distance).
     *
     * @param x the source positions of the frame
     */
    public FrameInstance firstFrame(double[] x) {
        return intraFrame(x, x, new int[0], new double[0], new double[0], new double[0]);
    }

    /**
     * The intra-frame terms of frame t alone, no anchor ({@code xPrevious} the source positions at
     * t − 1, {@code x} at t; the same at t = 1).
     */
    public FrameInstance intraFrame(double[] xPrevious, double[] x) {
        return intraFrame(xPrevious, x, new int[0], new double[0], new double[0], new double[0]);
    }

    /**
     * The terms of frame t ≥ 2.
     *
     * @param xPrevious the source positions at t − 1
     * @param x the source positions at t
     * @param solvedPrevious the already solved target positions x̂^{t−1}, fixed
     * @param targetRoots target positions at t of which only the roots' entries are read (the roots
     *     do not move with the angles; e.g. the angle-transfer positions of frame t)
     */
    public FrameInstance nextFrame(double[] xPrevious, double[] x, double[] solvedPrevious, double[] targetRoots) {
        int k = anchorVertex.length;
        double[] position = new double[3 * k];
        double[] distance = interFrame == InterFrame.POSITION ? zeroTargets : new double[k];
        // a method per anchor: this loop is short, so a cold run compiles no copy of it on the stack
        for (int i = 0; i < k; i++) {
            anchor(i, xPrevious, x, solvedPrevious, targetRoots, position, distance);
        }
        return intraFrame(xPrevious, x, anchorVertex, position, distance, anchorPriority);
    }

    /** Anchor i's position (and, for the distance forms, its target distance) of {@link #nextFrame}. */
    private void anchor(int i, double[] xPrevious, double[] x, double[] solvedPrevious, double[] targetRoots,
            double[] position, double[] distance) {
        int u = 3 * anchorSource[i];
        int r = 3 * anchorRootSource[i];
        int ut = 3 * anchorVertex[i];
        int rt = 3 * anchorRoot[i];
        double lever = leverRatio[i];
        double sq = 0;
        double sourceSq = 0;
        for (int c = 0; c < 3; c++) {
            double rootShift = targetRoots[rt + c] - solvedPrevious[rt + c];
            double relative = (x[u + c] - x[r + c]) - (xPrevious[u + c] - xPrevious[r + c]);
            double step = rootShift + lever * relative;
            double sourceStep = x[u + c] - xPrevious[u + c];
            sq += step * step;
            sourceSq += sourceStep * sourceStep;
            position[3 * i + c] = solvedPrevious[ut + c] + (interFrame == InterFrame.POSITION ? step : 0);
        }
        if (interFrame == InterFrame.DISTANCE) {
            distance[i] = Math.sqrt(sq);
        } else if (interFrame == InterFrame.DISTANCE_UNSCALED) {
            distance[i] = Math.sqrt(sourceSq);
        }
    }

    private FrameInstance intraFrame(double[] xPrevious, double[] x, int[] av, double[] ap, double[] ad,
            double[] aw) {
        int m = pairA.length;
        double[] targets = new double[m];
        double[] priorities = new double[m];
        pairTerms(xPrevious, x, targets, priorities);
        return new FrameInstance(pairA, pairB, targets, priorities, av, ap, ad, aw);
    }

    /**
     * δ and π of every intra-frame pair at source positions {@code x} ({@code xPrevious} at t − 1):
     * π = 1 for bones and for pairs whose interaction distance I = min over s ∈ [0, horizon] of
     * ‖r + s·w‖ (r = x_a − x_b, w its change since the previous frame) is below Δ, else the path
     * priority. One loop, the priority written out in it (C1, which runs a one-clip CLI run, does not
     * inline a method of its size).
     */
    private void pairTerms(double[] xPrevious, double[] x, double[] targets, double[] priorities) {
        final int[] sa = sourceA;
        final int[] sb = sourceB;
        final double[] scale = ratio;
        final boolean[] isBone = bone;
        final double[] path = basePriority;
        final double within = delta;
        final double horizon = horizonFrames;
        final double deltaSquared = within * within;
        for (int e = 0, m = sa.length; e < m; e++) {
            int u = 3 * sa[e];
            int v = 3 * sb[e];
            // ForwardKinematics.distance's arithmetic, r kept for the priority
            double rx = x[u] - x[v];
            double ry = x[u + 1] - x[v + 1];
            double rz = x[u + 2] - x[v + 2];
            double d = Math.sqrt(rx * rx + ry * ry + rz * rz);
            targets[e] = scale[e] * d;
            double pi;
            if (isBone[e] || d < within) {
                // bones; and I ≤ d < Δ
                pi = 1.0;
            } else {
                double wx = rx - (xPrevious[u] - xPrevious[v]);
                double wy = ry - (xPrevious[u + 1] - xPrevious[v + 1]);
                double wz = rz - (xPrevious[u + 2] - xPrevious[v + 2]);
                double rw = rx * wx + ry * wy + rz * wz;
                if (rw >= 0) {
                    // not approaching: s* = 0, I = d ≥ Δ
                    pi = path[e];
                } else {
                    // I² = ‖r + s*·w‖² = ‖r‖² + 2 s* ⟨r, w⟩ + s*² ‖w‖², compared with Δ² (same test as
                    // interactionDistance(...) < Δ, without the square roots)
                    double ww = wx * wx + wy * wy + wz * wz;
                    double sStar = Math.min(horizon, -rw / ww);
                    double interactionSquared = (rx * rx + ry * ry + rz * rz) + sStar * (2 * rw + sStar * ww);
                    pi = interactionSquared < deltaSquared ? 1.0 : path[e];
                }
            }
            priorities[e] = pi;
        }
    }

    /**
     * The sums of the intra-frame terms of frame t (source positions {@code x}, {@code xPrevious} at
     * t − 1) without building them: {@code out[0]} = Σ π δ², {@code out[1]} = Σ π (‖y_a − y_b‖ − δ)²,
     * {@code out[2]} = the same at {@code z} — what {@link #weightedTargetSquares} and
     * {@link #weightedSquaredErrors} give on {@link #nextFrame}'s terms, in the same order of summation.
     */
    public void pairSums(double[] xPrevious, double[] x, double[] y, double[] z, double[] out) {
        pairSums(xPrevious, x, y, z, out, pairBuffers());
    }

    /** {@link #pairSums(double[], double[], double[], double[], double[])} in the caller's {@code buffers} ({@link #pairBuffers}). */
    public void pairSums(double[] xPrevious, double[] x, double[] y, double[] z, double[] out, PairBuffers buffers) {
        int m = pairA.length;
        double[] targets = buffers.targets();
        double[] priorities = buffers.priorities();
        pairTerms(xPrevious, x, targets, priorities);
        double den = 0;
        double numY = 0;
        double numZ = 0;
        for (int e = 0; e < m; e++) {
            double target = targets[e];
            double pi = priorities[e];
            den += pi * target * target;
            double ry = ForwardKinematics.distance(y, pairA[e], pairB[e]) - target;
            numY += pi * ry * ry;
            double rz = ForwardKinematics.distance(z, pairA[e], pairB[e]) - target;
            numZ += pi * rz * rz;
        }
        out[0] = den;
        out[1] = numY;
        out[2] = numZ;
    }

    /** Room for one frame's δ and π of every intra-frame pair: a caller's own, for {@link #pairSums}. */
    public record PairBuffers(double[] targets, double[] priorities) {
    }

    /** New {@link PairBuffers} for this instance's pairs. */
    public PairBuffers pairBuffers() {
        return new PairBuffers(new double[pairA.length], new double[pairA.length]);
    }

    /**
     * The scale-free residual sqrt(Σ π (d − δ)² / Σ π δ²) of intra-frame terms (METHOD.md §3), from
     * their {@link #weightedSquaredErrors} and {@link #weightedTargetSquares} (or sums of them over
     * frames); 0 when there are no targets.
     */
    public static double relativeResidual(double weightedSquaredErrors, double weightedTargetSquares) {
        return weightedTargetSquares > 0 ? Math.sqrt(weightedSquaredErrors / weightedTargetSquares) : 0;
    }

    /** Σ π (d − δ)² over the intra-frame pairs of {@code terms} at positions {@code y}. */
    public static double weightedSquaredErrors(FrameInstance terms, double[] y) {
        double sum = 0;
        int[] a = terms.pairA();
        int[] b = terms.pairB();
        double[] target = terms.pairTarget();
        double[] prio = terms.pairPriority();
        for (int e = 0; e < a.length; e++) {
            int u = 3 * a[e];
            int v = 3 * b[e];
            double dx = y[u] - y[v];
            double dy = y[u + 1] - y[v + 1];
            double dz = y[u + 2] - y[v + 2];
            double diff = Math.sqrt(dx * dx + dy * dy + dz * dz) - target[e];
            sum += prio[e] * diff * diff;
        }
        return sum;
    }

    /** Σ π δ² over the intra-frame pairs of {@code terms}. */
    public static double weightedTargetSquares(FrameInstance terms) {
        double sum = 0;
        double[] target = terms.pairTarget();
        double[] prio = terms.pairPriority();
        for (int e = 0; e < target.length; e++) {
            sum += prio[e] * target[e] * target[e];
        }
        return sum;
    }
}

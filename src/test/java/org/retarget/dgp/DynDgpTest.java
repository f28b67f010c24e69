package org.retarget.dgp;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.LargeRigs;
import org.retarget.skeleton.Skeleton;

class DynDgpTest {
    private static final Skeleton BODY = SmallSkeletons.body();

    private static double[] rest(Skeleton s) {
        return s.restPositions();
    }

    private static int pair(FrameInstance f, int u, int v) {
        for (int e = 0; e < f.pairCount(); e++) {
            if (f.pairA()[e] == u && f.pairB()[e] == v) {
                return e;
            }
        }
        return -1;
    }

    private static Skeleton longerLeftArm() {
        double[] o = BODY.offsets();
        o[3 * 5] = 2.0; // left hand end (1,0,0) -> (2,0,0)
        return BODY.withOffsets(o);
    }

    @Test
    void aLongChainKeepsEveryPairWithItsPathLengthAndPriority() {
        // 2,001 joints + End Site: the former per-pair vertex lists needed ~4 GB here
        Skeleton chain = LargeRigs.chain(2001);
        int n = chain.vertexCount();
        DynDgp dgp = DynDgp.of(chain, SmallSkeletons.scaled(chain, 2), 0.1, InterFrame.POSITION);
        assertEquals((long) n * (n - 1) / 2, dgp.pairCount());
        FrameInstance f = dgp.firstFrame(rest(chain));
        int far = pair(f, 1, n - 1);
        // a straight chain: δ = 2 × the rest distance; P_max = n − 1 edges, |P| = n − 1 vertices
        assertEquals(2 * ForwardKinematics.distance(rest(chain), 1, n - 1), f.pairTarget()[far], 1e-9);
        assertEquals(2.0 / (n - 1), f.pairPriority()[far], 1e-12);
    }

    @Test
    void tooManyPairsAreRefusedWithTheLimit() {
        Skeleton chain = LargeRigs.chain(3200);
        org.retarget.skeleton.MorphologyException e = assertThrows(org.retarget.skeleton.MorphologyException.class,
                () -> DynDgp.of(chain, chain, 0.1, InterFrame.POSITION));
        assertTrue(e.getMessage().contains("3201 vertices"), e.getMessage());
    }

    @Test
    void pairsJoinedOnlyByZeroLengthBonesAreSkipped() {
        DynDgp dgp = DynDgp.of(BODY, BODY, 0.1, InterFrame.POSITION);
        FrameInstance f = dgp.firstFrame(rest(BODY));
        assertEquals(55 - 1, f.pairCount()); // only {0, 8} has τ = 0
        assertEquals(-1, pair(f, 0, 8));
        assertTrue(pair(f, 0, 9) >= 0);
        // the root and the zero-length hip do not move with the angles: no inter-frame terms
        assertEquals(11 - 2, dgp.anchorCount());
    }

    @Test
    void theJointsAboveTheBodysRootAreLeftOut() {
        // the body carried by the spine (1): the root above it only places it, the leg under the root
        // is another tree of the forest
        DynDgp dgp = DynDgp.of(BODY, longerLeftArm(), 1, 0.1, InterFrame.POSITION, Double.POSITIVE_INFINITY);
        FrameInstance f = dgp.firstFrame(rest(BODY));
        assertEquals(21 + 3, f.pairCount());
        for (int v = 1; v < BODY.vertexCount(); v++) {
            assertEquals(-1, pair(f, 0, v));
        }
        assertEquals(-1, pair(f, 4, 9));
        assertTrue(pair(f, 1, 2) >= 0 && pair(f, 8, 9) >= 0);
        // inter-frame terms for 2…7 and 9, 10; the left hand end's lever from the spine: (1 + 2) / (1 + 1)
        assertEquals(8, dgp.anchorCount());
        assertEquals(1.5, dgp.leverRatio(3), 1e-12);
        // from the root (the whole tree, where the spine has a term too): (2 + 1 + 2) / (2 + 1 + 1)
        assertEquals(5.0 / 4, DynDgp.of(BODY, longerLeftArm(), 0.1, InterFrame.POSITION).leverRatio(4), 1e-12);
        assertEquals(dgp.pairCount(), DynDgp.of(BODY, BODY, 0, 0.1, InterFrame.POSITION, 1).pairCount() - 30);
    }

    @Test
    void intraFrameTargetIsTheRatioOfPathWeightsTimesTheSourceDistance() {
        Skeleton target = longerLeftArm();
        DynDgp dgp = DynDgp.of(BODY, target, 0.1, InterFrame.POSITION);
        double[] x = rest(BODY);
        FrameInstance f = dgp.firstFrame(x);
        // the changed bone gets exactly its new length
        assertEquals(2.0, f.pairTarget()[pair(f, 4, 5)], 1e-15);
        // head end (3) to left hand end (5): τ = 3.5, τ̂ = 4.5, source distance sqrt(1.5² + 2²)
        double d = Math.hypot(1.5, 2.0);
        assertEquals(4.5 / 3.5 * d, f.pairTarget()[pair(f, 3, 5)], 1e-14);
        // unchanged paths keep the source distance
        assertEquals(Math.hypot(2.5, 1.5), f.pairTarget()[pair(f, 3, 7)], 1e-14);
    }

    @Test
    void prioritiesFollowPathLengthUnlessTheInteractionDistanceIsBelowDelta() {
        DynDgp dgp = DynDgp.of(BODY, BODY, 0.1, InterFrame.POSITION);
        assertEquals(6, dgp.diameterEdges());
        double[] x = rest(BODY);
        FrameInstance f = dgp.firstFrame(x);
        // bone
        assertEquals(1.0, f.pairPriority()[pair(f, 1, 2)]);
        // left hand end to foot end: |P| = 7, (6 − 7 + 2)/6
        assertEquals(1.0 / 6, f.pairPriority()[pair(f, 5, 10)], 1e-15);
        // head end to left hand end: |P| = 5
        assertEquals(3.0 / 6, f.pairPriority()[pair(f, 3, 5)], 1e-15);
        // a large Δ makes every pair closer than Δ
        FrameInstance all = DynDgp.of(BODY, BODY, 100, InterFrame.POSITION).firstFrame(x);
        for (double p : all.pairPriority()) {
            assertEquals(1.0, p);
        }
        assertEquals(1.0, DynDgp.pathPriority(2, 6));
        assertEquals(1.0 / 6, DynDgp.pathPriority(7, 6), 1e-15);
    }

    @Test
    void interactionDistanceIsTheClosestApproach() {
        // moving straight at each other: collision
        assertEquals(0, DynDgp.interactionDistance(2, 0, 0, -1, 0, 0, Double.POSITIVE_INFINITY), 1e-15);
        // moving apart: the current distance
        assertEquals(2, DynDgp.interactionDistance(2, 0, 0, 1, 0, 0, Double.POSITIVE_INFINITY), 1e-15);
        // passing by at offset 1
        assertEquals(1, DynDgp.interactionDistance(3, 1, 0, -1, 0, 0, Double.POSITIVE_INFINITY), 1e-15);
        // no relative motion (frame 1): the current distance
        assertEquals(5, DynDgp.interactionDistance(3, 4, 0, 0, 0, 0, Double.POSITIVE_INFINITY), 1e-15);
        // a horizon of one frame stops halfway
        assertEquals(1, DynDgp.interactionDistance(2, 0, 0, -1, 0, 0, 1), 1e-15);
        // symmetric in u and v: (r, w) -> (−r, −w)
        assertEquals(DynDgp.interactionDistance(3, 1, 2, -1, 0.5, 0, 10),
                DynDgp.interactionDistance(-3, -1, -2, 1, -0.5, 0, 10), 1e-15);
    }

    @Test
    void prioritiesAgreeWithTheInteractionDistanceOnARealClip() {
        Motion m = SmallSkeletons.real("cmu/05_20.bvh").frames(0, 120);
        Skeleton s = m.skeleton();
        ForwardKinematics fk = new ForwardKinematics(s);
        for (double horizon : new double[] {Double.POSITIVE_INFINITY, 3}) {
            DynDgp dgp = DynDgp.of(s, s, 2.5, InterFrame.POSITION, horizon);
            int ones = 0;
            for (int t = 1; t < 120; t += 7) {
                double[] now = fk.compute(m.frame(t)).positions().clone();
                double[] before = fk.compute(m.frame(t - 1)).positions().clone();
                FrameInstance f = dgp.nextFrame(before, now, now, now);
                for (int e = 0; e < f.pairCount(); e++) {
                    int a = 3 * f.pairA()[e];
                    int b = 3 * f.pairB()[e];
                    double i = DynDgp.interactionDistance(now[a] - now[b], now[a + 1] - now[b + 1],
                            now[a + 2] - now[b + 2],
                            now[a] - now[b] - (before[a] - before[b]), now[a + 1] - now[b + 1] - (before[a + 1] - before[b + 1]),
                            now[a + 2] - now[b + 2] - (before[a + 2] - before[b + 2]), horizon);
                    boolean bone = s.parent(f.pairB()[e]) == f.pairA()[e];
                    if (bone || i < 2.5) {
                        assertEquals(1.0, f.pairPriority()[e], "pair " + e + " at frame " + t);
                    } else {
                        assertTrue(f.pairPriority()[e] < 1.0, "pair " + e + " at frame " + t);
                    }
                    if (!bone && i < 2.5) {
                        ones++;
                    }
                }
            }
            assertTrue(ones > 0, "some pairs come within delta");
        }
    }

    @Test
    void anotherHorizonGivesTheInstanceBuiltWithIt() {
        Motion m = SmallSkeletons.real("cmu/05_20.bvh").frames(0, 120);
        Skeleton s = m.skeleton();
        ForwardKinematics fk = new ForwardKinematics(s);
        DynDgp unbounded = DynDgp.of(s, s, 2.5, InterFrame.POSITION).withAnchorWeight(41);
        DynDgp bounded = unbounded.withInteractionHorizon(3);
        DynDgp built = DynDgp.of(s, s, 2.5, InterFrame.POSITION, 3).withAnchorWeight(41);
        assertTrue(unbounded.withInteractionHorizon(Double.POSITIVE_INFINITY) == unbounded);
        assertEquals(41, bounded.anchorWeight());
        int differ = 0;
        for (int t = 1; t < 120; t += 7) {
            double[] now = fk.compute(m.frame(t)).positions().clone();
            double[] before = fk.compute(m.frame(t - 1)).positions().clone();
            FrameInstance a = bounded.nextFrame(before, now, now, now);
            FrameInstance b = built.nextFrame(before, now, now, now);
            assertArrayEquals(b.pairTarget(), a.pairTarget());
            assertArrayEquals(b.pairPriority(), a.pairPriority());
            assertArrayEquals(b.anchorPosition(), a.anchorPosition());
            double[] far = unbounded.nextFrame(before, now, now, now).pairPriority();
            for (int e = 0; e < far.length; e++) {
                differ += far[e] != a.pairPriority()[e] ? 1 : 0;
            }
        }
        // pairs whose line of motion passes within Δ only after more than 3 frames
        assertTrue(differ > 0);
    }

    /**
     * pairSums gives, bit for bit, the sums of nextFrame's terms (Σπδ² and Σπ(d − δ)² at two
     * position sets) on a real clip and a shortened target, across rigs' ratios included.
     */
    @Test
    void pairSumsEqualTheSumsOfTheTerms() {
        Motion m = SmallSkeletons.real("cmu/05_20.bvh").frames(0, 60);
        Skeleton s = m.skeleton();
        double[] offsets = s.offsets();
        for (int i = 0; i < offsets.length; i++) {
            offsets[i] *= 0.8 + 0.01 * (i % 7);
        }
        Skeleton target = s.withOffsets(offsets);
        ForwardKinematics fk = new ForwardKinematics(s);
        ForwardKinematics tk = new ForwardKinematics(target);
        DynDgp dgp = DynDgp.of(s, target, 2.5, InterFrame.POSITION, 3);
        double[] sums = new double[3];
        for (int t = 1; t < 60; t += 5) {
            double[] before = fk.compute(m.frame(t - 1)).positions().clone();
            double[] now = fk.compute(m.frame(t)).positions().clone();
            double[] y = tk.compute(m.frame(t)).positions().clone();
            double[] z = tk.compute(m.frame(t - 1)).positions().clone();
            FrameInstance f = dgp.nextFrame(before, now, z, y);
            dgp.pairSums(before, now, y, z, sums);
            assertEquals(DynDgp.weightedTargetSquares(f), sums[0], 0.0, "frame " + t);
            assertEquals(DynDgp.weightedSquaredErrors(f, y), sums[1], 0.0, "frame " + t);
            assertEquals(DynDgp.weightedSquaredErrors(f, z), sums[2], 0.0, "frame " + t);
            assertTrue(sums[1] > 0 && sums[2] > sums[1], "the test needs errors: " + sums[1] + ", " + sums[2]);
        }
    }

    @Test
    void approachingPairsGetPriorityOne() {
        DynDgp dgp = DynDgp.of(BODY, BODY, 0.1, InterFrame.POSITION);
        double[] prev = rest(BODY);
        double[] now = prev.clone();
        // the left hand end (5) heads straight for the foot end (10), still far away
        double[] dir = {now[30] - now[15], now[31] - now[16], now[32] - now[17]};
        for (int c = 0; c < 3; c++) {
            prev[15 + c] = now[15 + c] - 0.1 * dir[c];
        }
        FrameInstance f = dgp.nextFrame(prev, now, now, now);
        assertEquals(1.0, f.pairPriority()[pair(f, 5, 10)]);
        assertEquals(3.0 / 6, f.pairPriority()[pair(f, 3, 5)], 1e-15);
    }

    @Test
    void uniformScalingMakesThePositionTargetsTheScaledSourcePositions() {
        Motion source = SmallSkeletons.real("cmu/05_20.bvh").frames(0, 3);
        double s = 1.25;
        Skeleton target = SmallSkeletons.scaled(source.skeleton(), s);
        DynDgp dgp = DynDgp.of(source.skeleton(), target, 2.5, InterFrame.POSITION);
        ForwardKinematics fk = new ForwardKinematics(source.skeleton());
        double[] x0 = fk.compute(source.frame(0)).positions().clone();
        double[] x1 = fk.compute(source.frame(1)).positions().clone();
        double[] scaled0 = x0.clone();
        double[] scaled1 = x1.clone();
        for (int i = 0; i < x0.length; i++) {
            scaled0[i] *= s;
            scaled1[i] *= s;
        }
        FrameInstance f = dgp.nextFrame(x0, x1, scaled0, scaled1);
        for (int k = 0; k < f.anchorCount(); k++) {
            int u = f.anchorVertex()[k];
            for (int c = 0; c < 3; c++) {
                assertEquals(scaled1[3 * u + c], f.anchorPosition()[3 * k + c], 1e-9);
            }
            assertEquals(0, f.anchorTarget()[k]);
            assertEquals(1, f.anchorPriority()[k]);
            assertEquals(s, dgp.leverRatio(k), 1e-12);
        }
        // and every intra-frame target is s times the source distance
        for (int e = 0; e < f.pairCount(); e++) {
            int a = 3 * f.pairA()[e];
            int b = 3 * f.pairB()[e];
            double d = Math.sqrt(sq(x1[a] - x1[b]) + sq(x1[a + 1] - x1[b + 1]) + sq(x1[a + 2] - x1[b + 2]));
            assertEquals(s * d, f.pairTarget()[e], 1e-9);
        }
    }

    @Test
    void distanceFormsUseTheSolvedPreviousPositionAsCentre() {
        Skeleton target = SmallSkeletons.scaled(BODY, 2);
        double[] prev = rest(BODY);
        double[] now = prev.clone();
        now[15] += 0.3; // left hand end moves 0.3 along x
        double[] solved = rest(target);
        double[] roots = solved.clone();
        FrameInstance scaled = DynDgp.of(BODY, target, 0.1, InterFrame.DISTANCE).nextFrame(prev, now, solved, roots);
        FrameInstance literal = DynDgp.of(BODY, target, 0.1, InterFrame.DISTANCE_UNSCALED)
                .nextFrame(prev, now, solved, roots);
        FrameInstance position = DynDgp.of(BODY, target, 0.1, InterFrame.POSITION).nextFrame(prev, now, solved, roots);
        int k = 0;
        while (scaled.anchorVertex()[k] != 5) {
            k++;
        }
        assertEquals(2 * 0.3, scaled.anchorTarget()[k], 1e-12);
        assertEquals(0.3, literal.anchorTarget()[k], 1e-12);
        assertEquals(0, position.anchorTarget()[k]);
        assertArrayEquals(new double[] {solved[15], solved[16], solved[17]},
                new double[] {scaled.anchorPosition()[3 * k], scaled.anchorPosition()[3 * k + 1],
                    scaled.anchorPosition()[3 * k + 2]});
        assertEquals(solved[15] + 0.6, position.anchorPosition()[3 * k], 1e-12);
        // the root's own shift is the target's
        roots[0] += 1.0;
        FrameInstance moved = DynDgp.of(BODY, target, 0.1, InterFrame.POSITION).nextFrame(prev, now, solved, roots);
        assertEquals(solved[15] + 0.6 + 1.0, moved.anchorPosition()[3 * k], 1e-12);
    }

    @Test
    void residualIsZeroAtTheTargetsAndScaleFree() {
        DynDgp dgp = DynDgp.of(BODY, BODY, 0.1, InterFrame.POSITION);
        double[] x = rest(BODY);
        FrameInstance f = dgp.firstFrame(x);
        assertEquals(0, DynDgp.relativeResidual(DynDgp.weightedSquaredErrors(f, x), DynDgp.weightedTargetSquares(f)), 1e-15);
        double[] y = x.clone();
        for (int i = 0; i < y.length; i++) {
            y[i] *= 1.1;
        }
        assertEquals(0.1, DynDgp.relativeResidual(DynDgp.weightedSquaredErrors(f, y), DynDgp.weightedTargetSquares(f)), 1e-12);
    }

    @Test
    void rejectsBadArguments() {
        assertThrows(IllegalArgumentException.class, () -> DynDgp.of(BODY, BODY, -1, InterFrame.POSITION));
        Skeleton other = SmallSkeletons.real("cmu/05_20.bvh").skeleton();
        assertThrows(IllegalArgumentException.class, () -> DynDgp.of(BODY, other, 1, InterFrame.POSITION));
    }

    private static double sq(double v) {
        return v * v;
    }

    @Test
    void anchorWeightScalesEveryInterFrameTermAndBalancedMatchesTheIntraGroupsPathPriority() {
        DynDgp paper = DynDgp.of(BODY, BODY, 0.1, InterFrame.POSITION);
        double[] x = rest(BODY);
        FrameInstance one = paper.nextFrame(x, x, x, x);
        for (double w : one.anchorPriority()) {
            assertEquals(1.0, w);
        }
        DynDgp heavy = paper.withAnchorWeight(7.5);
        assertEquals(7.5, heavy.anchorWeight());
        FrameInstance seven = heavy.nextFrame(x, x, x, x);
        assertEquals(one.anchorCount(), seven.anchorCount());
        for (int k = 0; k < seven.anchorCount(); k++) {
            assertEquals(7.5, seven.anchorPriority()[k]);
            assertEquals(one.anchorPosition()[3 * k], seven.anchorPosition()[3 * k]);
        }
        assertArrayEquals(one.pairPriority(), seven.pairPriority());
        // balanced: Σ path priorities of the first frame (no interactions: Δ tiny) over the anchor count
        FrameInstance first = DynDgp.of(BODY, BODY, 1e-9, InterFrame.POSITION).firstFrame(x);
        double sum = 0;
        for (double p : first.pairPriority()) {
            sum += p;
        }
        assertEquals(sum / paper.anchorCount(), paper.balancedAnchorWeight(), 1e-12);
        assertThrows(IllegalArgumentException.class, () -> paper.withAnchorWeight(0));
        assertThrows(IllegalArgumentException.class, () -> paper.withAnchorWeight(Double.NaN));
    }
}

package org.retarget.dgp;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Arrays;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class StressTest {

    static Stream<String> realFiles() {
        return Stream.of("cmu/01_01.bvh", "cmu/variants/131_01_max.bvh", "other/misc/walk-cycle.bvh",
                "other/bvhio/bvhio_file2_jointRoot_6ch.bvh",
                "edge/channel_count/kevinxie_sample_del_1_joint2channels.bvh");
    }

    private static Motion read(String relative) {
        Path file = SharedBvhData.file(relative);
        return BvhReader.read(file).motion();
    }

    /** A chain of joints, each with the three rotation channels in {@code order}, and an End Site. */
    static Skeleton chain(String order, int joints, Random random) {
        Skeleton.Builder b = Skeleton.builder();
        List<Channel> rootChannels = new java.util.ArrayList<>(List.of(Channel.X_POSITION, Channel.Y_POSITION,
                Channel.Z_POSITION));
        rootChannels.addAll(channels(order));
        int parent = b.addJoint("root", -1, 0, 0, 0, rootChannels);
        for (int j = 1; j < joints; j++) {
            parent = b.addJoint("j" + j, parent, random.nextGaussian(), random.nextGaussian(),
                    random.nextGaussian(), channels(order));
        }
        b.addEndSite(parent, random.nextGaussian(), random.nextGaussian(), random.nextGaussian());
        // a side branch off the root, to have a vertex with two children
        int side = b.addJoint("side", 0, 1, 0.5, -0.3, channels(order));
        b.addEndSite(side, 0.2, 1.1, 0.4);
        return b.build();
    }

    private static List<Channel> channels(String order) {
        List<Channel> list = new java.util.ArrayList<>();
        for (char c : order.toCharArray()) {
            list.add(Channel.fromBvhName(c + "rotation"));
        }
        return list;
    }

    /**
     * Random terms: {@code pairs} random vertex pairs (a ≠ b) with targets the current distance
     * times a random factor and random priorities, and anchors on random vertices, half with target
     * 0 (target positions) and half with a positive target distance.
     */
    static FrameInstance randomTerms(int vertices, double[] x, int pairs, int anchors, double scale, Random random) {
        int[] a = new int[pairs];
        int[] b = new int[pairs];
        double[] delta = new double[pairs];
        double[] pi = new double[pairs];
        for (int e = 0; e < pairs; e++) {
            a[e] = random.nextInt(vertices);
            do {
                b[e] = random.nextInt(vertices);
            } while (b[e] == a[e]);
            double d = Math.sqrt(dist2(x, a[e], b[e]));
            delta[e] = d * (0.5 + random.nextDouble());
            pi[e] = 0.1 + random.nextDouble();
        }
        int[] u = new int[anchors];
        double[] y = new double[3 * anchors];
        double[] target = new double[anchors];
        double[] w = new double[anchors];
        for (int k = 0; k < anchors; k++) {
            u[k] = random.nextInt(vertices);
            for (int c = 0; c < 3; c++) {
                y[3 * k + c] = x[3 * u[k] + c] + 0.2 * scale * random.nextGaussian();
            }
            target[k] = k % 2 == 0 ? 0 : 0.1 * scale * random.nextDouble();
            w[k] = 1;
        }
        return new FrameInstance(a, b, delta, pi, u, y, target, w);
    }

    private static double dist2(double[] x, int a, int b) {
        double s = 0;
        for (int c = 0; c < 3; c++) {
            double r = x[3 * a + c] - x[3 * b + c];
            s += r * r;
        }
        return s;
    }

    /** max_k |g_k − fd_k| / max(‖g‖∞, tiny), with central differences of step h. */
    private static double gradientError(Stress stress, double[] theta, double h) {
        int n = theta.length;
        double[] g = new double[n];
        stress.valueAndGradient(theta, g);
        double[] scratch = new double[n];
        double worst = 0;
        double norm = 0;
        for (int k = 0; k < n; k++) {
            double[] t = theta.clone();
            t[k] = theta[k] + h;
            double plus = stress.valueAndGradient(t, scratch);
            t[k] = theta[k] - h;
            double minus = stress.valueAndGradient(t, scratch);
            double fd = (plus - minus) / (2 * h);
            worst = Math.max(worst, Math.abs(fd - g[k]));
            norm = Math.max(norm, Math.abs(g[k]));
        }
        assertTrue(norm > 0, "a zero gradient shows nothing");
        return worst / norm;
    }

    private static void checkGradient(Skeleton target, double[] row, long seed) {
        checkGradient(target, row, seed, null);
    }

    private static void checkGradient(Skeleton target, double[] row, long seed, boolean[] worldHeld) {
        Random random = new Random(seed);
        ForwardKinematics fk = new ForwardKinematics(target).compute(row);
        double scale = Math.max(target.height(), 1e-3);
        FrameInstance terms = randomTerms(target.vertexCount(), fk.positions().clone(), 200, 12, scale, random);
        Stress stress = new Stress(target, worldHeld);
        stress.setFrame(terms, row);
        double[] theta = stress.variablesOf(row, new double[stress.variableCount()]);
        for (int k = 0; k < theta.length; k++) {
            theta[k] += 0.3 * random.nextGaussian();
        }
        double error = gradientError(stress, theta, 1e-6);
        assertTrue(error < 1e-6, "relative gradient error " + error);
    }

    @ParameterizedTest
    @MethodSource("realFiles")
    void gradientMatchesCentralDifferencesOnRealSkeletons(String file) {
        Motion motion = read(file);
        Skeleton s = motion.skeleton();
        // the target: every offset scaled differently, as a morphology change would
        double[] offsets = s.offsets();
        Random random = new Random(3);
        for (int i = 0; i < offsets.length; i++) {
            offsets[i] *= 0.6 + 0.8 * random.nextDouble();
        }
        Skeleton target = s.withOffsets(offsets);
        for (int frame : new int[] {0, motion.frameCount() / 2, motion.frameCount() - 1}) {
            checkGradient(target, motion.frame(frame), 11 + frame);
        }
    }

    /**
     * Joints of {@code s} that have rotation channels, every {@code every}-th of them from
     * {@code first}: world-held vertices for the tests, nested ones included.
     */
    private static boolean[] someJoints(Skeleton s, int first, int every) {
        boolean[] held = new boolean[s.vertexCount()];
        int seen = 0;
        for (int v = 1; v < s.vertexCount(); v++) {
            boolean rotates = false;
            for (int k = 0; k < s.channelCount(v); k++) {
                rotates |= s.channel(v, k).isRotation();
            }
            if (rotates && seen++ % every == first) {
                held[v] = true;
            }
        }
        return held;
    }

    /**
     * World-held vertices (class comment of {@link Stress}): the gradient matches central
     * differences with a vertex's world rotation held and its subtree translated, on real skeletons
     * and in every rotation order.
     */
    @ParameterizedTest
    @MethodSource("realFiles")
    void gradientWithWorldHeldVerticesMatchesCentralDifferences(String file) {
        Motion motion = read(file);
        Skeleton s = motion.skeleton();
        for (int frame : new int[] {0, motion.frameCount() / 2}) {
            checkGradient(s, motion.frame(frame), 31 + frame, someJoints(s, 1, 4));
            checkGradient(s, motion.frame(frame), 37 + frame, someJoints(s, 0, 2));
        }
        Random random = new Random(8);
        for (String order : List.of("XYZ", "ZYX", "YZX")) {
            Skeleton chain = chain(order, 6, random);
            double[] row = new double[chain.channelCount()];
            for (int i = 0; i < row.length; i++) {
                row[i] = random.nextGaussian();
            }
            checkGradient(chain, row, 3, someJoints(chain, 1, 2));
        }
    }

    /**
     * What holding a world rotation means: the world-held vertex's rotation is the base row's
     * whatever θ, so its subtree's bone directions stay the base row's while the joints above
     * turn, and its own channels move nothing.
     */
    @Test
    void aWorldHeldVertexKeepsTheBaseRowsWorldRotation() {
        Motion motion = read("cmu/01_01.bvh");
        Skeleton s = motion.skeleton();
        int held = s.indexOf("LeftShoulder");
        boolean[] worldHeld = new boolean[s.vertexCount()];
        worldHeld[held] = true;
        double[] row = motion.frame(30);
        Stress stress = new Stress(s, worldHeld);
        stress.setFrame(randomTerms(s.vertexCount(), new double[3 * s.vertexCount()], 3, 1, 1, new Random(1)), row);
        double[] theta = stress.variablesOf(row, new double[stress.variableCount()]);
        Random random = new Random(4);
        for (int k = 0; k < theta.length; k++) {
            theta[k] += 0.4 * random.nextGaussian();
        }
        double[] g = new double[theta.length];
        stress.valueAndGradient(theta, g);
        double[] x = stress.positions().clone();
        double[] base = new ForwardKinematics(s).compute(row).positions();
        double[] turned = new ForwardKinematics(s).compute(stress.writeVariables(theta, row.clone())).positions();
        // the bone below the held joint (LeftShoulder → LeftArm) keeps the base row's world direction
        int child = s.indexOf("LeftArm");
        for (int c = 0; c < 3; c++) {
            assertEquals(base[3 * child + c] - base[3 * held + c], x[3 * child + c] - x[3 * held + c], 1e-9 * s.height());
        }
        // the held joint's own position is where its parent's turn puts it, as without holding
        for (int c = 0; c < 3; c++) {
            assertEquals(turned[3 * held + c], x[3 * held + c], 1e-9 * s.height());
        }
        assertTrue(Math.abs(turned[3 * child] - x[3 * child]) > 1e-3 * s.height(), "holding changed nothing");
        int first = 0;
        for (int v = 0; v < held; v++) {
            for (int k = 0; k < s.channelCount(v); k++) {
                first += s.channel(v, k).isRotation() ? 1 : 0;
            }
        }
        for (int k = first; k < first + 3; k++) {
            assertEquals(0, g[k], 0.0, "the held joint's own channel " + k);
        }
    }

    /**
     * The kinematic diagonal against its definition: Σ 2π (∂d/∂θ_k)² over every term end, each
     * derivative from central differences of the term's distance with that end moved and its
     * partner held where it was (an anchor with target 0: 2w ‖∂x_u/∂θ_k‖²), on a real skeleton
     * with random terms, both ends anywhere in the tree.
     */
    @ParameterizedTest
    @MethodSource("realFiles")
    void kinematicDiagonalMatchesCentralDifferencesOfEachEndAlone(String file) {
        Skeleton target = read(file).skeleton();
        checkKinematicDiagonal(file, null);
        // and with world-held vertices, whose subtrees translate with them
        checkKinematicDiagonal(file, someJoints(target, 1, 3));
    }

    private static void checkKinematicDiagonal(String file, boolean[] worldHeld) {
        Motion motion = read(file);
        Skeleton target = motion.skeleton();
        double[] row = motion.frame(motion.frameCount() / 2);
        Random random = new Random(5);
        ForwardKinematics fk = new ForwardKinematics(target).compute(row);
        FrameInstance terms = randomTerms(target.vertexCount(), fk.positions().clone(), 150, 12,
                Math.max(target.height(), 1e-3), random);
        Stress stress = new Stress(target, worldHeld);
        stress.setFrame(terms, row);
        double[] theta = stress.variablesOf(row, new double[stress.variableCount()]);
        double[] diagonal = stress.kinematicDiagonal(theta, new double[theta.length]);
        double[] at = positionsAt(stress, theta);
        double h = 1e-6;
        double worst = 0;
        double largest = 0;
        for (int k = 0; k < theta.length; k++) {
            double[] t = theta.clone();
            t[k] = theta[k] + h;
            double[] plus = positionsAt(stress, t);
            t[k] = theta[k] - h;
            double[] minus = positionsAt(stress, t);
            double expected = 0;
            for (int e = 0; e < terms.pairCount(); e++) {
                int a = terms.pairA()[e];
                int b = terms.pairB()[e];
                double byA = (distance(plus, a, at, b) - distance(minus, a, at, b)) / (2 * h);
                double byB = (distance(at, a, plus, b) - distance(at, a, minus, b)) / (2 * h);
                expected += 2 * terms.pairPriority()[e] * (byA * byA + byB * byB);
            }
            for (int q = 0; q < terms.anchorCount(); q++) {
                int u = terms.anchorVertex()[q];
                double w = 2 * terms.anchorPriority()[q];
                double[] y = Arrays.copyOfRange(terms.anchorPosition(), 3 * q, 3 * q + 3);
                if (terms.anchorTarget()[q] == 0) {
                    for (int c = 0; c < 3; c++) {
                        double derivative = (plus[3 * u + c] - minus[3 * u + c]) / (2 * h);
                        expected += w * derivative * derivative;
                    }
                } else {
                    double derivative = (distance(plus, u, y, 0) - distance(minus, u, y, 0)) / (2 * h);
                    expected += w * derivative * derivative;
                }
            }
            worst = Math.max(worst, Math.abs(expected - diagonal[k]));
            largest = Math.max(largest, expected);
        }
        assertTrue(largest > 0, "a zero diagonal shows nothing");
        assertTrue(worst < 1e-5 * largest, "largest error " + worst + " of " + largest);
    }

    private static double[] positionsAt(Stress stress, double[] theta) {
        stress.valueAndGradient(theta, new double[theta.length]);
        return stress.positions().clone();
    }

    /** ‖x_a − y_b‖ of vertex a in {@code x} and vertex b in {@code y}. */
    private static double distance(double[] x, int a, double[] y, int b) {
        double s = 0;
        for (int c = 0; c < 3; c++) {
            double r = x[3 * a + c] - y[3 * b + c];
            s += r * r;
        }
        return Math.sqrt(s);
    }

    @ParameterizedTest
    @ValueSource(strings = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})
    void gradientMatchesCentralDifferencesInEveryRotationOrder(String order) {
        Random random = new Random(order.hashCode());
        Skeleton s = chain(order, 6, random);
        for (int trial = 0; trial < 5; trial++) {
            double[] row = new double[s.channelCount()];
            for (int i = 0; i < row.length; i++) {
                row[i] = random.nextGaussian() * (i < 3 ? 5 : 1);
            }
            checkGradient(s, row, 100 * trial + order.hashCode());
        }
    }

    /**
     * Pairs in the order DynDgp makes them (a ascending, b = a+1, a+2, …, some skipped), which the
     * pair loop cuts into long segments, alternating on one Stress with a random instance, so that
     * the segments are rebuilt and reused.
     */
    @Test
    void gradientWithOrderedPairsAndChangingInstances() {
        Motion motion = read("cmu/01_01.bvh");
        Skeleton s = motion.skeleton();
        int n = s.vertexCount();
        double[] row = motion.frame(40);
        double[] x = new ForwardKinematics(s).compute(row).positions().clone();
        java.util.List<int[]> kept = new java.util.ArrayList<>();
        int index = 0;
        for (int a = 0; a < n; a++) {
            for (int b = a + 1; b < n; b++) {
                if (index++ % 7 != 3) {
                    kept.add(new int[] {a, b});
                }
            }
        }
        int m = kept.size();
        int[] pa = new int[m];
        int[] pb = new int[m];
        double[] delta = new double[m];
        double[] pi = new double[m];
        Random random = new Random(21);
        for (int e = 0; e < m; e++) {
            pa[e] = kept.get(e)[0];
            pb[e] = kept.get(e)[1];
            delta[e] = Math.sqrt(dist2(x, pa[e], pb[e])) * (0.8 + 0.4 * random.nextDouble());
            pi[e] = 0.2 + random.nextDouble();
        }
        FrameInstance ordered = new FrameInstance(pa, pb, delta, pi, new int[] {5}, new double[] {1, 2, 3},
                new double[] {0}, new double[] {1});
        FrameInstance other = randomTerms(n, x, 50, 3, s.height(), random);
        Stress stress = new Stress(s);
        double[] theta = stress.variablesOf(row, new double[stress.variableCount()]);
        for (int k = 0; k < theta.length; k++) {
            theta[k] += 0.2 * random.nextGaussian();
        }
        for (FrameInstance terms : List.of(ordered, other, ordered)) {
            stress.setFrame(terms, row);
            double error = gradientError(stress, theta, 1e-6);
            assertTrue(error < 1e-6, "relative gradient error " + error);
        }
        // the value by hand at these angles
        stress.setFrame(ordered, row);
        double value = stress.valueAndGradient(theta, new double[theta.length]);
        double[] y = stress.positions();
        double expected = 0;
        for (int e = 0; e < m; e++) {
            double r = Math.sqrt(dist2(y, pa[e], pb[e])) - delta[e];
            expected += pi[e] * r * r;
        }
        expected += (y[15] - 1) * (y[15] - 1) + (y[16] - 2) * (y[16] - 2) + (y[17] - 3) * (y[17] - 3);
        assertEquals(expected, value, 1e-9 * expected);
    }

    /**
     * Random trees (any parent before the child, several roots possible) with random channel lists:
     * any subset of the six channels in any order on each joint, End Sites here and there.
     */
    @Test
    void gradientOnRandomTreesWithRandomChannelLists() {
        Random random = new Random(77);
        Channel[] all = Channel.values();
        for (int trial = 0; trial < 25; trial++) {
            Skeleton.Builder b = Skeleton.builder();
            int joints = 2 + random.nextInt(12);
            for (int j = 0; j < joints; j++) {
                int parent = j == 0 || random.nextInt(10) == 0 ? -1 : random.nextInt(j);
                List<Channel> list = new java.util.ArrayList<>(List.of(all));
                java.util.Collections.shuffle(list, random);
                List<Channel> channels = List.copyOf(list.subList(0, random.nextInt(7)));
                // depth-first order: a joint's parent must be added before it; End Sites go last here
                b.addJoint("j" + j, parent, random.nextGaussian(), random.nextGaussian(), random.nextGaussian(),
                        channels);
            }
            for (int e = 0; e < 3; e++) {
                b.addEndSite(random.nextInt(joints), random.nextGaussian(), random.nextGaussian(),
                        random.nextGaussian());
            }
            Skeleton s = b.build();
            if (new Stress(s).variableCount() == 0) {
                continue;
            }
            double[] row = new double[s.channelCount()];
            for (int i = 0; i < row.length; i++) {
                row[i] = 2 * random.nextGaussian();
            }
            checkGradient(s, row, trial);
            // and the fused forward kinematics agrees with ForwardKinematics on such layouts
            Stress stress = new Stress(s);
            stress.setFrame(randomTerms(s.vertexCount(), new double[3 * s.vertexCount()], 3, 1, 1, random), row);
            stress.valueAndGradient(stress.variablesOf(row, new double[stress.variableCount()]),
                    new double[stress.variableCount()]);
            assertArrayEquals(new ForwardKinematics(s).compute(row).positions(), stress.positions(), 1e-12);
        }
    }

    /** A joint with rotation channels interleaved with position channels, and one with none. */
    @Test
    void gradientWithInterleavedAndMissingChannels() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("root", -1, 1, 2, 3, List.of(Channel.Y_ROTATION, Channel.X_POSITION,
                Channel.Z_ROTATION, Channel.Z_POSITION));
        int j1 = b.addJoint("j1", root, 0, 1, 0, List.of());
        int j2 = b.addJoint("j2", j1, 0.5, 1, 0, List.of(Channel.X_ROTATION, Channel.Y_POSITION, Channel.Y_ROTATION));
        b.addEndSite(j2, 0, 1, 0.3);
        int j3 = b.addJoint("j3", root, -1, 0, 0.2, List.of(Channel.Z_ROTATION));
        b.addEndSite(j3, -1, 0, 0);
        Skeleton s = b.build();
        Random random = new Random(5);
        double[] row = new double[s.channelCount()];
        for (int i = 0; i < row.length; i++) {
            row[i] = random.nextGaussian();
        }
        checkGradient(s, row, 5);
        assertArrayEquals(new int[] {0, 2, 4, 6, 7}, new Stress(s).variableColumns());
    }

    /** Positions of Stress's fused FK equal ForwardKinematics, and δ = actual distances give 0. */
    @ParameterizedTest
    @MethodSource("realFiles")
    void zeroAtTheSourceAnglesWithExactTargets(String file) {
        Motion motion = read(file);
        Skeleton s = motion.skeleton();
        int n = s.vertexCount();
        double[] row = motion.frame(motion.frameCount() / 3);
        double[] x = new ForwardKinematics(s).compute(row).positions().clone();
        Random random = new Random(9);
        FrameInstance random0 = randomTerms(n, x, 300, 10, s.height(), random);
        double[] delta = random0.pairTarget().clone();
        for (int e = 0; e < delta.length; e++) {
            delta[e] = Math.sqrt(dist2(x, random0.pairA()[e], random0.pairB()[e]));
        }
        double[] y = random0.anchorPosition().clone();
        for (int k = 0; k < random0.anchorCount(); k++) {
            System.arraycopy(x, 3 * random0.anchorVertex()[k], y, 3 * k, 3);
        }
        FrameInstance exact = new FrameInstance(random0.pairA(), random0.pairB(), delta, random0.pairPriority(),
                random0.anchorVertex(), y, new double[random0.anchorCount()], random0.anchorPriority());
        Stress stress = new Stress(s);
        stress.setFrame(exact, row);
        double[] theta = stress.variablesOf(row, new double[stress.variableCount()]);
        double[] g = new double[theta.length];
        double value = stress.valueAndGradient(theta, g);
        double h = s.height();
        assertArrayEquals(x, stress.positions(), 1e-12 * h);
        assertEquals(0, value, 1e-20 * h * h * 300);
        for (double gk : g) {
            assertEquals(0, gk, 1e-9 * h * h);
        }
        // and a perturbed posture has a positive stress
        theta[theta.length - 1] += 0.5;
        assertTrue(stress.valueAndGradient(theta, g) > 0);
    }

    @Test
    void relativeResidualByHand() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("root", -1, 0, 0, 0, List.of(Channel.Z_ROTATION));
        b.addEndSite(root, 1, 0, 0);
        Skeleton s = b.build();
        // pair (0,1) at distance 1 with target 2, π = 0.5; anchor at vertex 1 toward (1, 0, 3), target 0, w = 2
        FrameInstance terms = new FrameInstance(new int[] {0}, new int[] {1}, new double[] {2}, new double[] {0.5},
                new int[] {1}, new double[] {1, 0, 3}, new double[] {0}, new double[] {2});
        Stress stress = new Stress(s);
        stress.setFrame(terms, new double[] {0});
        double[] g = new double[1];
        assertEquals(0.5 * 1 + 2 * 9, stress.valueAndGradient(new double[] {0}, g), 1e-12);
        // the reported residual is over the pairs only: numerator 0.5·1, denominator 0.5·4
        assertEquals(0.5, DynDgp.relativeResidual(DynDgp.weightedSquaredErrors(terms, stress.positions()),
                DynDgp.weightedTargetSquares(terms)), 1e-12);
    }
}

package org.retarget.bench;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.OptionalDouble;
import org.retarget.bvh.BvhReader;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.InterFrame;
import org.retarget.dgp.Stress;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import org.retarget.solve.BoxProjection;
import org.retarget.solve.SpgOptions;
import org.retarget.solve.SpgResult;
import org.retarget.solve.SpgSolver;

/**
 * The cost of one stress+gradient evaluation ({@link Stress#valueAndGradient}) on real frames,
 * side by side with plain forward kinematics and with whole SPG solves.
 *
 * <p>{@code scripts/bench Stress [--warmup N] [--rounds N] [FILE.bvh] [--frames N] [--evals N]}; by
 * default {@code ../shared/data/bvh/cmu/01_03.bvh}, the first 256 frames, 30 evaluations per frame.
 * The instance is the real one ({@link DynDgp}, clavicles LeftArm/RightArm offsets × 0.7, Δ = 0.1 ×
 * height, inter-frame target positions): every kept pair (τ > 0) and one anchor per moving vertex.
 * Tasks, each over all frames:
 * <ul>
 * <li>{@code fk}: {@link ForwardKinematics#compute} of the frame row, {@code evals} times per frame;</li>
 * <li>{@code stress-no-terms}: the same with no pairs and anchors (fused kinematics, cos/sin and the
 *     back pass only);</li>
 * <li>{@code baseline}: {@link StressBaseline}, the first version of {@link Stress}, on the same work;</li>
 * <li>{@code stress}: {@link Stress#valueAndGradient} at the frame's transferred angles,
 *     {@code evals} times per frame (after one {@link Stress#setFrame});</li>
 * <li>{@code spg}: the frame loop in small, as the pipeline runs it by default: one
 *     {@link SpgSolver#minimize} per frame from t−1's solution plus the source's change of angles,
 *     inter-frame target positions from t−1's solved positions, box ±π, relative decrease 3e-3
 *     over M = 10, ε = 1e-8, at most 200 iterations and 400 evaluations, λ carried over.</li>
 * </ul>
 * Then, in thread CPU time (which a loaded machine disturbs less than wall time), {@code baseline},
 * {@code stress} and {@code floor} ({@link #pairFloor}: per pair only the gather, the square root and
 * the division that no evaluation can skip) in many short interleaved rounds, and the frame loop.
 * Prints µs per call of each, the machine-independent counts, and the arithmetic of one evaluation.
 */
public final class StressBenchmark {

    private StressBenchmark() {
    }

    /**
     * The arithmetic no evaluation can skip, for the pairs: gather both positions, one square root
     * (the distance) and one division (δ/d, in the force factor) per pair, summed.
     */
    static double pairFloor(FrameInstance terms, double[] x) {
        int[] a = terms.pairA();
        int[] b = terms.pairB();
        double[] target = terms.pairTarget();
        double sum = 0;
        for (int e = 0; e < a.length; e++) {
            int ia = 3 * a[e];
            int ib = 3 * b[e];
            double rx = x[ia] - x[ib];
            double ry = x[ia + 1] - x[ib + 1];
            double rz = x[ia + 2] - x[ib + 2];
            sum += target[e] / Math.sqrt(rx * rx + ry * ry + rz * rz);
        }
        return sum;
    }

    public static void main(String[] args) {
        Bench bench = Bench.fromArgs(args);
        Path file = Path.of("../shared/data/bvh/cmu/01_03.bvh");
        int frames = 256;
        int evals = 30;
        List<String> rest = bench.rest();
        for (int i = 0; i < rest.size(); i++) {
            switch (rest.get(i)) {
                case "--frames" -> frames = Integer.parseInt(rest.get(++i));
                case "--evals" -> evals = Integer.parseInt(rest.get(++i));
                default -> file = Path.of(rest.get(i));
            }
        }
        Motion motion = BvhReader.read(file).motion();
        Skeleton source = motion.skeleton();
        double[] offsets = source.offsets();
        for (String name : new String[] {"LeftArm", "RightArm"}) {
            int v = source.indexOf(name);
            for (int c = 0; c < 3; c++) {
                offsets[3 * v + c] *= 0.7;
            }
        }
        Skeleton target = source.withOffsets(offsets);
        frames = Math.min(frames, motion.frameCount());
        DynDgp dgp = DynDgp.of(source, target, 0.1 * source.height(), InterFrame.POSITION);

        int n = source.vertexCount();
        ForwardKinematics sourceFk = new ForwardKinematics(source);
        ForwardKinematics targetFk = new ForwardKinematics(target);
        Stress stress = new Stress(target);
        double[][] rows = new double[frames][];
        double[][] thetas = new double[frames][];
        FrameInstance[] terms = new FrameInstance[frames];
        double[][] sourcePositions = new double[frames][];
        double[][] transferPositions = new double[frames][];
        double[] xPrevious = null;
        double[] transferPrevious = null;
        for (int t = 0; t < frames; t++) {
            rows[t] = motion.frame(t);
            double[] x = sourceFk.compute(rows[t]).positions().clone();
            double[] transfer = targetFk.compute(rows[t]).positions().clone();
            terms[t] = t == 0 ? dgp.firstFrame(x) : dgp.nextFrame(xPrevious, x, transferPrevious, transfer);
            thetas[t] = stress.variablesOf(rows[t], new double[stress.variableCount()]);
            xPrevious = x;
            transferPrevious = transfer;
            sourcePositions[t] = x;
            transferPositions[t] = transfer;
        }
        // every second evaluation at angles that all differ: Stress keeps the kinematics of vertices whose
        // angles did not change (as the pinned ones within a frame), and an evaluation here is a full one
        double[][] nearby = new double[frames][];
        for (int t = 0; t < frames; t++) {
            nearby[t] = thetas[t].clone();
            for (int j = 0; j < nearby[t].length; j++) {
                nearby[t][j] += 1e-9;
            }
        }
        int pairs = terms[frames - 1].pairCount();
        int anchors = terms[frames - 1].anchorCount();
        int variables = stress.variableCount();
        System.out.printf(Locale.ROOT, "%s: %d frames used, %d vertices, %d variables, %d pairs, %d anchors, "
                + "%d evaluations per frame%n", file, frames, n, variables, pairs, anchors, evals);

        final int frameCount = frames;
        final int evalCount = evals;
        double[] gradient = new double[variables];
        SpgSolver solver = new SpgSolver(SpgOptions.defaults().withRelativeDecreaseTolerance(3e-3)
                .withProjectedGradientTolerance(1e-8).withMaxIterations(200).withMaxEvaluations(400));
        long[] spgEvaluations = new long[1];
        long[] spgIterations = new long[1];
        int[] stopCounts = new int[org.retarget.solve.StopReason.values().length];
        StressBaseline baseline = new StressBaseline(target);
        Stress kinematicsOnly = new Stress(target);
        kinematicsOnly.setFrame(new FrameInstance(new int[0], new int[0], new double[0], new double[0],
                new int[0], new double[0], new double[0], new double[0]), rows[0]);
        List<Bench.Task> tasks = List.of(
                Bench.task("fk", 0, () -> {
                    long sum = 0;
                    for (int t = 0; t < frameCount; t++) {
                        for (int e = 0; e < evalCount; e++) {
                            sum += (long) targetFk.compute(rows[t]).positions()[3 * n - 1];
                        }
                    }
                    return sum;
                }),
                Bench.task("stress-no-terms", 0, () -> {
                    double sum = 0;
                    for (int t = 0; t < frameCount; t++) {
                        for (int e = 0; e < evalCount; e++) {
                            sum += kinematicsOnly.valueAndGradient(e % 2 == 0 ? thetas[t] : nearby[t], gradient) + gradient[0];
                        }
                    }
                    return (long) sum;
                }),
                Bench.task("baseline", 0, () -> {
                    double sum = 0;
                    for (int t = 0; t < frameCount; t++) {
                        baseline.setFrame(terms[t], rows[t]);
                        for (int e = 0; e < evalCount; e++) {
                            sum += baseline.valueAndGradient(e % 2 == 0 ? thetas[t] : nearby[t], gradient);
                        }
                    }
                    return (long) sum;
                }),
                Bench.task("stress", 0, () -> {
                    double sum = 0;
                    for (int t = 0; t < frameCount; t++) {
                        stress.setFrame(terms[t], rows[t]);
                        for (int e = 0; e < evalCount; e++) {
                            sum += stress.valueAndGradient(e % 2 == 0 ? thetas[t] : nearby[t], gradient);
                        }
                    }
                    return (long) sum;
                }),
                Bench.task("spg", 0, () -> {
                    // the frame loop in small: frame t starts at t−1's solution plus the source's
                    // change of angles, its inter-frame targets come from t−1's solved positions
                    double sum = 0;
                    long count = 0;
                    OptionalDouble lambda = OptionalDouble.empty();
                    double[] theta0 = new double[variables];
                    double[] solvedRow = rows[0].clone();
                    double[] solvedPrevious = null;
                    double[] previousTheta = null;
                    long iterationCount = 0;
                    int[] stops = new int[stopCounts.length];
                    for (int t = 0; t < frameCount; t++) {
                        FrameInstance instance;
                        if (t == 0) {
                            System.arraycopy(thetas[0], 0, theta0, 0, variables);
                            instance = terms[0];
                        } else {
                            for (int j = 0; j < variables; j++) {
                                theta0[j] = previousTheta[j] + (thetas[t][j] - thetas[t - 1][j]);
                            }
                            instance = dgp.nextFrame(sourcePositions[t - 1], sourcePositions[t], solvedPrevious,
                                    transferPositions[t]);
                        }
                        stress.setFrame(instance, rows[t]);
                        SpgResult r = solver.minimize(stress::valueAndGradient,
                                BoxProjection.around(theta0, Math.PI), theta0, lambda);
                        lambda = OptionalDouble.of(r.lastSpectralStep());
                        sum += r.value();
                        count += r.evaluations();
                        iterationCount += r.iterations();
                        stops[r.stopReason().ordinal()]++;
                        previousTheta = r.x();
                        System.arraycopy(rows[t], 0, solvedRow, 0, solvedRow.length);
                        stress.writeVariables(previousTheta, solvedRow);
                        solvedPrevious = targetFk.compute(solvedRow).positions().clone();
                    }
                    spgEvaluations[0] = count;
                    spgIterations[0] = iterationCount;
                    System.arraycopy(stops, 0, stopCounts, 0, stops.length);
                    return (long) sum;
                }));
        List<Bench.Result> results = bench.run(tasks);
        bench.print(results, "stress");
        double perCall = (double) frameCount * evalCount;
        Bench.Result fk = results.get(0);
        Bench.Result bare = results.get(1);
        Bench.Result base = results.get(2);
        Bench.Result st = results.get(3);
        Bench.Result spg = results.get(4);
        double evalsPerFrame = (double) spgEvaluations[0] / frameCount;
        StringBuilder stopText = new StringBuilder();
        for (org.retarget.solve.StopReason reason : org.retarget.solve.StopReason.values()) {
            stopText.append(' ').append(reason).append('=').append(stopCounts[reason.ordinal()]);
        }
        System.out.printf(Locale.ROOT, "spg counts: %.2f iterations and %.2f evaluations per frame (%.2f line-search "
                + "rejections); stops:%s%n", (double) spgIterations[0] / frameCount, evalsPerFrame,
                (spgEvaluations[0] - spgIterations[0] - frameCount) / (double) frameCount, stopText);
        System.out.printf(Locale.ROOT, "fk:     %.3f us per call (median), %.3f (min)%n",
                fk.medianNanos() / perCall / 1e3, fk.minNanos() / perCall / 1e3);
        System.out.printf(Locale.ROOT, "stress without terms (fused fk with cos/sin + back pass): %.3f us%n",
                bare.medianNanos() / perCall / 1e3);
        System.out.printf(Locale.ROOT, "baseline (first version, c62b64a): %.3f us per evaluation (median), "
                + "%.3f (min)%n", base.medianNanos() / perCall / 1e3, base.minNanos() / perCall / 1e3);
        System.out.printf(Locale.ROOT, "stress: %.3f us per evaluation (median), %.3f (min)%n",
                st.medianNanos() / perCall / 1e3, st.minNanos() / perCall / 1e3);
        System.out.printf(Locale.ROOT, "spg:    %.1f evaluations per frame, %.1f us per frame, %.3f us per "
                + "evaluation incl. solver, %.0f frames/s%n", evalsPerFrame,
                spg.medianNanos() / frameCount / 1e3, spg.medianNanos() / spgEvaluations[0] / 1e3,
                frameCount / (spg.medianNanos() / 1e9));
        // the same two side by side in thread CPU time, which a loaded machine disturbs less than
        // wall time: many short interleaved rounds, minimum and median
        java.lang.management.ThreadMXBean threads = java.lang.management.ManagementFactory.getThreadMXBean();
        int cpuRounds = 200;
        int cpuFrames = Math.min(frameCount, 32);
        long[][] cpu = new long[3][cpuRounds];
        double sink = 0;
        double[][] positions = new double[cpuFrames][];
        for (int t = 0; t < cpuFrames; t++) {
            stress.setFrame(terms[t], rows[t]);
            stress.valueAndGradient(thetas[t], gradient);
            positions[t] = stress.positions().clone();
        }
        for (int r = -20; r < cpuRounds; r++) {
            for (int k = 0; k < 3; k++) {
                long t0 = threads.getCurrentThreadCpuTime();
                for (int t = 0; t < cpuFrames; t++) {
                    if (k == 0) {
                        baseline.setFrame(terms[t], rows[t]);
                    } else if (k == 1) {
                        stress.setFrame(terms[t], rows[t]);
                    }
                    for (int e = 0; e < evalCount; e++) {
                        double[] at = e % 2 == 0 ? thetas[t] : nearby[t];
                        sink += k == 0 ? baseline.valueAndGradient(at, gradient)
                                : k == 1 ? stress.valueAndGradient(at, gradient)
                                : pairFloor(terms[t], positions[t]);
                    }
                }
                long t1 = threads.getCurrentThreadCpuTime();
                if (r >= 0) {
                    cpu[k][r] = t1 - t0;
                }
            }
        }
        double cpuCalls = (double) cpuFrames * evalCount;
        String[] cpuNames = {"baseline", "stress", "floor"};
        for (int k = 0; k < 3; k++) {
            java.util.Arrays.sort(cpu[k]);
            System.out.printf(Locale.ROOT, "%-8s thread CPU: %.3f us per evaluation (min), %.3f (median) of %d "
                    + "interleaved rounds%n", cpuNames[k], cpu[k][0] / cpuCalls / 1e3,
                    cpu[k][cpuRounds / 2] / cpuCalls / 1e3, cpuRounds);
        }
        System.out.printf(Locale.ROOT, "speed-up over the first version (CPU medians): %.2fx (checksum %.0f)%n",
                (double) cpu[0][cpuRounds / 2] / cpu[1][cpuRounds / 2], sink);
        long[] spgCpu = new long[9];
        for (int r = 0; r < spgCpu.length; r++) {
            long t0 = threads.getCurrentThreadCpuTime();
            sink += tasks.get(4).body().getAsLong();
            spgCpu[r] = threads.getCurrentThreadCpuTime() - t0;
        }
        java.util.Arrays.sort(spgCpu);
        double spgMedian = spgCpu[spgCpu.length / 2];
        System.out.printf(Locale.ROOT, "spg      thread CPU: %.1f us per frame (median of %d), %.0f frames/s, %.3f us per "
                + "evaluation incl. solver and instance building%n", spgMedian / frameCount / 1e3, spgCpu.length,
                frameCount / (spgMedian / 1e9), spgMedian / spgEvaluations[0] / 1e3);
        // arithmetic of one evaluation (floating-point operations, counting sqrt and div as one each)
        long fkFlops = (long) variables * 24 + (long) n * 18;
        long pairFlops = (long) pairs * 25;
        long anchorFlops = (long) anchors * 14;
        long backFlops = (long) n * 30 + (long) variables * 5;
        long total = fkFlops + pairFlops + anchorFlops + backFlops;
        System.out.printf(Locale.ROOT, "arithmetic per evaluation: %d flops (fk %d + %d cos/sin, pairs %d incl. "
                + "%d sqrt + %d div, anchors %d, back pass %d); at the median %.2f Gflop/s%n", total, fkFlops,
                2 * variables, pairFlops, pairs, pairs, anchorFlops, backFlops,
                total / (st.medianNanos() / perCall));
    }
}

package org.retarget.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.retarget.bvh.BvhReader;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.InterFrame;
import org.retarget.dgp.Stress;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.skeleton.Morphology;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.RunSummary;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Speed of distance-based retargeting (the frame loop is single-threaded; the smoothing runs behind it
 * on a helper thread, {@code retarget, 1 thread} on the loop's own):
 * {@code scripts/bench Retarget [--warmup N] [--rounds N] [FILE.bvh] [SHOULDER_FACTOR]}, by default
 * {@code ../shared/data/bvh/cmu/01_03.bvh} (4511 frames, 38 vertices) with the clavicles
 * (LeftShoulder→LeftArm, RightShoulder→RightArm) scaled by 0.7, default settings.
 *
 * <p>Tasks, side by side: {@code retarget} (the whole run with the default tolerance, including
 * the final measuring pass), {@code retarget, 1 thread} (the same without the helper thread), {@code one-evaluation} (the same run limited to one evaluation per
 * frame: the floor of this design — building each frame's instance, forward kinematics, one
 * stress+gradient, the measuring pass), and {@code evaluations} (4511 stress+gradient evaluations
 * on one fixed frame: the cost of an evaluation alone). Printed: frames/s, evaluations per frame
 * (machine-independent), µs per evaluation, and thread CPU time next to wall time, since the
 * machine is shared.
 */
public final class RetargetBenchmark {

    private RetargetBenchmark() {
    }

    /** The clavicles of a CMU-style skeleton scaled by {@code factor}. */
    static Skeleton shoulders(Skeleton s, double factor) {
        double[] o = s.offsets();
        for (String name : List.of("LeftArm", "RightArm")) {
            int v = s.indexOf(name);
            for (int a = 0; a < 3; a++) {
                o[3 * v + a] *= factor;
            }
        }
        return s.withOffsets(o);
    }

    public static void main(String[] args) {
        Bench bench = Bench.fromArgs(args.length == 0 ? new String[] {"--warmup", "2", "--rounds", "5"} : args);
        List<String> rest = bench.rest();
        Path file = Path.of(rest.isEmpty() ? "../shared/data/bvh/cmu/01_03.bvh" : rest.get(0));
        double factor = rest.size() > 1 ? Double.parseDouble(rest.get(1)) : 0.7;
        Motion source = BvhReader.read(file).motion();
        Skeleton target = shoulders(source.skeleton(), factor);
        DgpSettings settings = DgpSettings.defaults();
        DistanceRetargeting dgp = DistanceRetargeting.of(settings, AngleTransfer.of(RootTranslation.COPY, 1));
        DistanceRetargeting oneThread = dgp.withThreads(1);
        DistanceRetargeting floor = DistanceRetargeting.of(
                settings.withSpg(settings.spg().withMaxEvaluations(1)), AngleTransfer.of(RootTranslation.COPY, 1));
        int frames = source.frameCount();

        // one fixed frame (the middle one, after its predecessor) for the evaluation-only task
        DynDgp instance = DynDgp.of(source.skeleton(), target, settings.delta(source.skeleton().height()),
                InterFrame.POSITION);
        ForwardKinematics fk = new ForwardKinematics(source.skeleton());
        double[] x0 = fk.compute(source.frame(frames / 2 - 1)).positions().clone();
        double[] x1 = fk.compute(source.frame(frames / 2)).positions().clone();
        FrameInstance terms = instance.nextFrame(x0, x1, x0, x1);
        Stress stress = new Stress(target);
        double[] row = source.frame(frames / 2);
        stress.setFrame(terms, row);
        int[] columns = stress.variableColumns();
        double[] theta = new double[columns.length];
        for (int j = 0; j < columns.length; j++) {
            theta[j] = row[columns[j]];
        }
        double[] gradient = new double[theta.length];
        double[] nearby = theta.clone();
        for (int j = 0; j < nearby.length; j++) {
            nearby[j] += 1e-9;
        }

        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        long[] cpu = new long[4];
        RunSummary[] last = new RunSummary[2];
        List<Bench.Result> results = bench.run(List.of(
                Bench.task("retarget", 0, () -> {
                    long c = threads.getCurrentThreadCpuTime();
                    DgpRun r = dgp.run(source, Morphology.identity(source.skeleton()).withOffsetsOf(target, "the target"), i -> { });
                    cpu[0] += threads.getCurrentThreadCpuTime() - c;
                    last[0] = r.summary();
                    return r.summary().evaluations();
                }),
                Bench.task("one-evaluation", 0, () -> {
                    long c = threads.getCurrentThreadCpuTime();
                    DgpRun r = floor.run(source, Morphology.identity(source.skeleton()).withOffsetsOf(target, "the target"), i -> { });
                    cpu[1] += threads.getCurrentThreadCpuTime() - c;
                    last[1] = r.summary();
                    return r.summary().evaluations();
                }),
                Bench.task("retarget, 1 thread", 0, () -> {
                    long c = threads.getCurrentThreadCpuTime();
                    DgpRun r = oneThread.run(source, Morphology.identity(source.skeleton()).withOffsetsOf(target, "the target"),
                            i -> { });
                    cpu[3] += threads.getCurrentThreadCpuTime() - c;
                    return r.summary().evaluations();
                }),
                Bench.task("evaluations", 0, () -> {
                    long c = threads.getCurrentThreadCpuTime();
                    double sum = 0;
                    for (int t = 0; t < frames; t++) {
                        // every variable changes, so that each evaluation is a full one (Stress keeps
                        // the kinematics of vertices whose angles did not change)
                        sum += stress.valueAndGradient(t % 2 == 0 ? theta : nearby, gradient);
                    }
                    cpu[2] += threads.getCurrentThreadCpuTime() - c;
                    return (long) sum;
                })));
        int calls = bench.rounds() + 0;
        RunSummary r = last[0];
        System.out.printf(Locale.ROOT, "%s: %d frames, %d vertices, %d pairs + %d inter-frame terms, clavicles x%.2f%n",
                file, frames, source.skeleton().vertexCount(), r.pairs(), r.anchors(), factor);
        bench.print(results, "one-evaluation");
        Bench.Result full = results.get(0);
        Bench.Result one = results.get(1);
        Bench.Result single = results.get(2);
        Bench.Result evals = results.get(3);
        double evalMicros = evals.medianNanos() / 1e3 / frames;
        System.out.printf(Locale.ROOT, "retarget (default): %.0f frames/s wall (median), %.1f evaluations/frame "
                + "(max %d), %.1f iterations/frame, residual %.4f vs transfer %.4f, acceleration x%.3f%n",
                frames / (full.medianNanos() / 1e9), r.meanEvaluations(), r.maxEvaluations(), r.meanIterations(),
                r.residual(), r.transferResidual(), r.accelerationRatio());
        System.out.printf(Locale.ROOT, "the same on 1 thread (the smoothing on the solve's thread): %.0f frames/s wall, "
                + "%.0f frames/s of that thread's CPU; with the helper: %.0f of the solve thread's CPU%n",
                frames / (single.medianNanos() / 1e9), frames / (cpu[3] / 1e9 / (calls + warmups(args))),
                frames / (cpu[0] / 1e9 / (calls + warmups(args))));
        System.out.printf(Locale.ROOT, "one evaluation per frame: %.0f frames/s wall; the default run costs %.2fx that%n",
                frames / (one.medianNanos() / 1e9), full.medianNanos() / one.medianNanos());
        System.out.printf(Locale.ROOT, "stress+gradient: %.2f us per evaluation (median wall); %.2f us CPU (mean)%n",
                evalMicros, cpu[2] / 1e3 / frames / (bench.rounds() + warmups(args)));
        System.out.printf(Locale.ROOT, "CPU time per run (mean over all calls): retarget %.3f s (%.0f frames/s), "
                + "one-evaluation %.3f s%n", cpu[0] / 1e9 / (calls + warmups(args)),
                frames / (cpu[0] / 1e9 / (calls + warmups(args))), cpu[1] / 1e9 / (calls + warmups(args)));
    }

    private static int warmups(String[] args) {
        for (int i = 0; i + 1 < args.length; i++) {
            if (args[i].equals("--warmup")) {
                return Integer.parseInt(args[i + 1]);
            }
        }
        return args.length == 0 ? 2 : 5;
    }
}

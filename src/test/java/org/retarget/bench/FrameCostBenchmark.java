package org.retarget.bench;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.retarget.bvh.BvhReader;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.InterFrame;
import org.retarget.dgp.Stress;
import org.retarget.pipeline.DeviationSmoothing;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.skeleton.Morphology;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.PlantedFeet;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Where a frame's time goes outside the stress: {@code scripts/bench FrameCost [--warmup N] [--rounds N]
 * [FILE.bvh]} (default cmu/01_03, clavicles × 0.7). Each task runs one component of dgp's frame loop
 * over every frame of the clip, side by side: forward kinematics of one pose, the frame's instance
 * ({@link DynDgp#nextFrame}), one stress+gradient evaluation, the kinematic diagonal of the
 * preconditioner, the planted-feet detection and the smoothing of a whole clip, and the whole run at
 * one evaluation per frame (which also holds the measuring pass and the bookkeeping). Printed in µs
 * per frame, and as evaluations' worth.
 */
public final class FrameCostBenchmark {

    private FrameCostBenchmark() {
    }

    public static void main(String[] args) {
        Bench bench = Bench.fromArgs(args.length == 0 ? new String[] {"--warmup", "3", "--rounds", "7"} : args);
        List<String> rest = bench.rest();
        Path file = Path.of(rest.isEmpty() ? "../shared/data/bvh/cmu/01_03.bvh" : rest.get(0));
        Motion source = BvhReader.read(file).motion();
        Skeleton target = RetargetBenchmark.shoulders(source.skeleton(), 0.7);
        Motion onTarget = source.onSkeleton(target);
        int frames = source.frameCount();
        DgpSettings settings = DgpSettings.defaults();
        DynDgp dgp = DynDgp.of(source.skeleton(), target, settings.delta(source.skeleton().height()),
                InterFrame.POSITION);
        ForwardKinematics fk = new ForwardKinematics(source.skeleton());
        double[][] positions = new double[frames][];
        for (int t = 0; t < frames; t++) {
            positions[t] = fk.compute(source.frame(t)).positions().clone();
        }
        Stress stress = new Stress(target);
        int[] columns = stress.variableColumns();
        double[][] theta = new double[frames][columns.length];
        for (int t = 0; t < frames; t++) {
            stress.variablesOf(source.frame(t), theta[t]);
        }
        FrameInstance[] instances = new FrameInstance[frames];
        instances[0] = dgp.firstFrame(positions[0]);
        for (int t = 1; t < frames; t++) {
            instances[t] = dgp.nextFrame(positions[t - 1], positions[t], positions[t - 1], positions[t]);
        }
        double[] gradient = new double[columns.length];
        double[] diagonal = new double[columns.length];
        double[] row = new double[source.skeleton().channelCount()];
        DistanceRetargeting floor = DistanceRetargeting.of(settings.withSpg(settings.spg().withMaxEvaluations(1)),
                AngleTransfer.of(RootTranslation.COPY, 1));
        List<Bench.Result> results = bench.run(List.of(
                Bench.task("forward kinematics", 0, () -> {
                    double s = 0;
                    for (int t = 0; t < frames; t++) {
                        s += fk.compute(source.copyFrame(t, row)).positions()[3];
                    }
                    return (long) s;
                }),
                Bench.task("instance", 0, () -> {
                    long s = 0;
                    for (int t = 1; t < frames; t++) {
                        s += dgp.nextFrame(positions[t - 1], positions[t], positions[t - 1], positions[t]).pairCount();
                    }
                    return s;
                }),
                Bench.task("evaluation", 0, () -> {
                    double s = 0;
                    for (int t = 0; t < frames; t++) {
                        stress.setFrame(instances[t], source.frame(t));
                        s += stress.valueAndGradient(theta[t], gradient);
                    }
                    return (long) s;
                }),
                Bench.task("kinematic diagonal", 0, () -> {
                    double s = 0;
                    for (int t = 0; t < frames; t++) {
                        stress.setFrame(instances[t], source.frame(t));
                        s += stress.kinematicDiagonal(theta[t], diagonal)[0];
                    }
                    return (long) s;
                }),
                Bench.task("planted feet (clip)", 0, () -> PlantedFeet.of(source, 1).count()),
                Bench.task("smoothing (clip)", 0,
                        () -> DeviationSmoothing.smooth(onTarget, onTarget, 1).frameCount()),
                Bench.task("run, 1 evaluation", 0,
                        () -> floor.run(source, Morphology.identity(source.skeleton()).withOffsetsOf(target, "the target"), i -> { }).summary().evaluations())));
        System.out.printf(Locale.ROOT, "%s: %d frames, %d vertices, %d pairs, %d variables%n", file, frames,
                source.skeleton().vertexCount(), instances[1].pairCount(), columns.length);
        double evaluation = results.get(2).medianNanos() / frames;
        System.out.printf(Locale.ROOT, "%-24s %12s %14s%n", "task", "us/frame", "evaluations");
        for (Bench.Result r : results) {
            double perFrame = r.medianNanos() / frames;
            System.out.printf(Locale.ROOT, "%-24s %12.2f %14.2f%n", r.name(), perFrame / 1e3, perFrame / evaluation);
        }
        System.out.printf(Locale.ROOT, "(median of %d rounds after warm-up, side by side)%n", bench.rounds());
    }
}

package org.retarget.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.retarget.bvh.BvhReader;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.RootTranslation;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Every shared real file outside {@code edge/} as the character (a CMU clip onto it) and as the clip
 * (onto the CMU rig): {@code scripts/bench CrossRigSweep [--frames N] [--clip FILE] [--rig FILE]}.
 * Per file and direction: refused (which core joints) or the mapped vertex count, the dgp residual
 * against the transfer's, the acceleration ratio, evaluations per frame, and whether every output
 * value is finite; failures are printed with their exception. The spread, not the best case.
 */
public final class CrossRigSweepBenchmark {
    private CrossRigSweepBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        int frames = 200;
        Path data = Path.of("../shared/data/bvh");
        Path clipFile = data.resolve("cmu/05_20.bvh");
        Path rigFile = data.resolve("cmu/01_03.bvh");
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--frames" -> frames = Integer.parseInt(args[++i]);
                case "--clip" -> clipFile = Path.of(args[++i]);
                case "--rig" -> rigFile = Path.of(args[++i]);
                default -> throw new IllegalArgumentException("unknown argument " + args[i]);
            }
        }
        List<Path> files = new ArrayList<>();
        try (Stream<Path> s = Files.walk(data)) {
            s.filter(p -> p.toString().endsWith(".bvh") && !p.toString().contains("/edge/")).sorted()
                    .forEach(files::add);
        }
        Motion clip = BvhReader.read(clipFile).motion().frames(0, frames);
        Skeleton rig = BvhReader.readSkeleton(rigFile);
        DistanceRetargeting dgp = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        int refused = 0;
        int failed = 0;
        int ran = 0;
        List<Double> residualRatios = new ArrayList<>();
        List<Double> accelerations = new ArrayList<>();
        List<Double> evaluations = new ArrayList<>();
        System.out.println("| file | direction | mapped | dgp / transfer residual | acc | ev/f | finite |");
        System.out.println("|---|---|---|---|---|---|---|");
        for (Path f : files) {
            String name = data.relativize(f).toString();
            Motion other;
            try {
                other = BvhReader.read(f).motion();
            } catch (RuntimeException e) {
                System.out.println("| " + name + " | | unreadable: " + e.getMessage() + " |");
                continue;
            }
            for (boolean onto : new boolean[] {true, false}) {
                Motion source = onto ? clip : other.frames(0, Math.min(frames, other.frameCount()));
                Skeleton target = onto ? other.skeleton() : rig;
                String direction = onto ? "clip onto it" : "it onto CMU";
                try {
                    Correspondence map = Correspondence.automatic(source.skeleton(), target);
                    if (!map.unmappedCore().isEmpty()) {
                        refused++;
                        System.out.println("| " + name + " | " + direction + " | refused: "
                                + String.join(", ", map.unmappedCore()) + " |");
                        continue;
                    }
                    DgpRun run = dgp.run(source, Morphology.onto(map), done -> { });
                    boolean finite = finite(run.output()) && finite(run.transfer());
                    ran++;
                    if (!map.isIdentity()) {
                        // the spread over the runs across rigs (on one tree the transfer can be exact)
                        residualRatios.add(run.summary().residual() / run.summary().transferResidual());
                        accelerations.add(run.summary().accelerationRatio());
                        evaluations.add(run.summary().meanEvaluations());
                    }
                    System.out.printf(Locale.ROOT, "| %s | %s | %d/%d | %.4f / %.4f | %.2f× | %.1f | %s |%n", name,
                            direction, map.mappedCount(), target.vertexCount(), run.summary().residual(),
                            run.summary().transferResidual(), run.summary().accelerationRatio(),
                            run.summary().meanEvaluations(), finite ? "yes" : "NO");
                } catch (RuntimeException e) {
                    failed++;
                    System.out.println("| " + name + " | " + direction + " | FAILED: " + e + " |");
                }
            }
        }
        System.out.printf(Locale.ROOT, "%d runs (%d across rigs), %d refused, %d failed; across rigs: dgp/transfer"
                + " residual %s; acceleration %s; evaluations per frame %s%n", ran, accelerations.size(), refused, failed,
                spread(residualRatios), spread(accelerations), spread(evaluations));
    }

    private static boolean finite(Motion m) {
        for (double v : m.values()) {
            if (!Double.isFinite(v)) {
                return false;
            }
        }
        double[] x = ForwardKinematics.positionsOfAllFrames(m);
        for (double v : x) {
            if (!Double.isFinite(v)) {
                return false;
            }
        }
        return true;
    }

    /** min / median / max. */
    private static String spread(List<Double> values) {
        if (values.isEmpty()) {
            return "-";
        }
        List<Double> v = new ArrayList<>(values);
        v.sort(null);
        return String.format(Locale.ROOT, "min %.2f, median %.2f, max %.2f", v.get(0), v.get(v.size() / 2),
                v.get(v.size() - 1));
    }
}

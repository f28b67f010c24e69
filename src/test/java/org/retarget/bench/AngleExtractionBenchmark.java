package org.retarget.bench;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.retarget.bvh.BvhReader;
import org.retarget.represent.AncestorChains;
import org.retarget.represent.AncestorRule;
import org.retarget.represent.AngleExtractor;
import org.retarget.represent.BoneLengths;
import org.retarget.represent.PositionRebuilder;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

/**
 * Frames per second of (ζ, ω) extraction, the inner loop of {@code retarget stats} and
 * {@code retarget check}, side by side with plain forward kinematics (its first half) and with the
 * NeRF inverse.
 *
 * <p>{@code scripts/bench AngleExtraction [--warmup N] [--rounds N] [FILE.bvh]}; default
 * {@code ../shared/data/bvh/cmu/01_03.bvh} (4511 frames, 38 vertices). Tasks, each over every frame
 * of the file: {@code fk} ({@link ForwardKinematics#compute}), {@code angles}
 * ({@link AngleExtractor#extract}: FK, then ζ and ω of every vertex outside R), {@code rebuild}
 * ({@link PositionRebuilder#rebuild}: FK of R, then NeRF for the others) and {@code read} (parsing
 * the file, for scale: what a stats run pays per frame besides the angles).
 */
public final class AngleExtractionBenchmark {

    private AngleExtractionBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        Bench bench = Bench.fromArgs(args);
        Path file = Path.of(bench.rest().isEmpty() ? "../shared/data/bvh/cmu/01_03.bvh" : bench.rest().get(0));
        Motion motion = BvhReader.read(file).motion();
        AncestorChains chains = AncestorChains.of(motion.skeleton(), BoneLengths.of(motion).lengths(),
                AncestorRule.SKIP_ZERO_LENGTH);
        int n = motion.skeleton().vertexCount();
        int frames = motion.frameCount();
        int c = motion.skeleton().channelCount();
        double[] rows = motion.values();
        int angled = n - chains.sizeOfR();
        ForwardKinematics fk = new ForwardKinematics(motion.skeleton());
        AngleExtractor extractor = new AngleExtractor(chains);
        PositionRebuilder rebuilder = new PositionRebuilder(chains);
        double[] zeta = new double[frames * n];
        double[] omega = new double[frames * n];
        double[] row = new double[c];
        for (int t = 0; t < frames; t++) {
            System.arraycopy(rows, t * c, row, 0, c);
            extractor.extract(row, zeta, omega, t * n);
        }
        double[] x = new double[3 * n];
        System.out.printf(Locale.ROOT, "%s: %d frames, %d vertices, %d with (zeta, omega) per frame, %d in R%n", file,
                frames, n, angled, chains.sizeOfR());
        List<Bench.Result> results = bench.run(List.of(
                Bench.task("fk", 0, () -> {
                    long s = 0;
                    for (int t = 0; t < frames; t++) {
                        System.arraycopy(rows, t * c, row, 0, c);
                        s += Double.doubleToRawLongBits(fk.compute(row).positions()[3 * n - 1]);
                    }
                    return s;
                }),
                Bench.task("angles", 0, () -> {
                    double[] z = new double[n];
                    double[] w = new double[n];
                    long s = 0;
                    for (int t = 0; t < frames; t++) {
                        System.arraycopy(rows, t * c, row, 0, c);
                        extractor.extract(row, z, w, 0);
                        s += Double.doubleToRawLongBits(w[n - 1]);
                    }
                    return s;
                }),
                Bench.task("rebuild", 0, () -> {
                    long s = 0;
                    for (int t = 0; t < frames; t++) {
                        System.arraycopy(rows, t * c, row, 0, c);
                        s += Double.doubleToRawLongBits(rebuilder.rebuild(row, zeta, omega, t * n, x)[3 * n - 1]);
                    }
                    return s;
                }),
                Bench.task("read", java.nio.file.Files.size(file), () -> BvhReader.read(file).motion().frameCount())));
        bench.print(results, "fk");
        for (Bench.Result r : results) {
            double perSecond = frames / (r.medianNanos() / 1e9);
            System.out.printf(Locale.ROOT, "%-8s %,12.0f frames/s  %8.3f us/frame  %7.1f ns per angled vertex%n",
                    r.name(), perSecond, r.medianNanos() / 1e3 / frames, r.medianNanos() / frames / angled);
        }
    }
}

package org.retarget.bench;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.retarget.analysis.AngleDatabase;
import org.retarget.analysis.DatabaseSampler;
import org.retarget.analysis.JointStatistics;
import org.retarget.analysis.SamplingOptions;
import org.retarget.analysis.plot.HeatMapPlotter;
import org.retarget.analysis.plot.PngWriters;
import org.retarget.bvh.BvhReader;
import org.retarget.represent.AncestorRule;

/**
 * {@code scripts/bench PngEncoder}: the project's PNG writer against {@code ImageIO.write} on what
 * {@code retarget stats} writes — the 760×480 heat map of LeftHand from all frames of cmu/01_03 —
 * median time per picture (rounds alternate the two writers) and the file size.
 */
public final class PngEncoderBenchmark {
    private PngEncoderBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        Bench bench = Bench.fromArgs(args.length == 0 ? new String[] {"--warmup", "5", "--rounds", "15"} : args);
        DatabaseSampler sampler = DatabaseSampler.with(new SamplingOptions(1, 1, 1, 2, AncestorRule.SKIP_ZERO_LENGTH));
        sampler.add("01_03", BvhReader.read(Path.of("../shared/data/bvh/cmu/01_03.bvh")).motion());
        AngleDatabase db = sampler.database();
        JointStatistics hand = db.joint("LeftHand").orElseThrow();
        BufferedImage image = HeatMapPlotter.withNote("cmu/01_03").chart(hand, "")
                .createBufferedImage(HeatMapPlotter.WIDTH, HeatMapPlotter.HEIGHT);
        long[] sizes = new long[2];
        List<Bench.Result> results = bench.run(List.of(
                Bench.task("PngEncoder", 0, () -> sizes[0] = encode(image, true)),
                Bench.task("ImageIO", 0, () -> sizes[1] = encode(image, false))));
        for (int i = 0; i < 2; i++) {
            System.out.printf(Locale.ROOT, "%-12s %7.2f ms median  %8d bytes%n", results.get(i).name(),
                    results.get(i).medianNanos() / 1e6, sizes[i]);
        }
        System.out.printf(Locale.ROOT, "ImageIO / PngEncoder: %.2fx the time, %.2fx the size%n",
                results.get(1).medianNanos() / results.get(0).medianNanos(), sizes[1] / (double) sizes[0]);
    }

    private static long encode(BufferedImage image, boolean project) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(1 << 20);
        try {
            if (project) {
                PngWriters.project(image, out);
            } else {
                ImageIO.write(image, "png", out);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.size();
    }
}

package org.retarget.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Path;
import java.util.Locale;
import org.retarget.bvh.BvhReader;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.RunSummary;
import org.retarget.skeleton.Motion;

/**
 * Memory of a long clip: {@code JAVA_OPTS=-Xmx1g scripts/bench LongClip [FRAMES] [FILE.bvh]}. Builds a
 * clip of FRAMES frames (default 100,000) by playing cmu/01_03 forwards and backwards (ping-pong,
 * so there are no jumps) with {@link Motion#ofOwned}, retargets it with the clavicles × 0.7 and the
 * default settings, and prints the heap limit, the peak heap use (the sum of the heap pools' peaks,
 * an upper bound) and the run's figures. The motions themselves take frames × channels × 8 bytes
 * each (source, transfer baseline, output).
 */
public final class LongClipBenchmark {

    private LongClipBenchmark() {
    }

    public static void main(String[] args) {
        int frames = args.length > 0 ? Integer.parseInt(args[0]) : 100_000;
        Path file = Path.of(args.length > 1 ? args[1] : "../shared/data/bvh/cmu/01_03.bvh");
        Motion clip = BvhReader.read(file).motion();
        int c = clip.skeleton().channelCount();
        double[] values = new double[frames * c];
        double[] row = new double[c];
        int n = clip.frameCount();
        for (int t = 0; t < frames; t++) {
            int k = t % (2 * n - 2);
            clip.copyFrame(k < n ? k : 2 * n - 2 - k, row);
            System.arraycopy(row, 0, values, t * c, c);
        }
        Motion source = Motion.ofOwned(clip.skeleton(), clip.frameTimeSeconds(), frames, values);
        clip = null;
        DistanceRetargeting dgp = DistanceRetargeting.of(DgpSettings.defaults(),
                AngleTransfer.of(RootTranslation.COPY, 1));
        long start = System.nanoTime();
        DgpRun run = dgp.run(source, DgpCases.shoulders(source, 0.7), i -> { });
        double seconds = (System.nanoTime() - start) / 1e9;
        RunSummary s = run.summary();
        long peak = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                peak += pool.getPeakUsage().getUsed();
            }
        }
        System.out.printf(Locale.ROOT, "%d frames x %d channels (%.0f MB per motion); heap limit %.0f MB; peak heap"
                + " use <= %.0f MB%n", frames, c, frames * (double) c * 8 / 1e6,
                Runtime.getRuntime().maxMemory() / 1e6, peak / 1e6);
        System.out.printf(Locale.ROOT, "retargeted in %.1f s (%.0f frames/s), %.1f evaluations/frame, residual %.5f vs"
                + " transfer %.5f, acceleration x%.3f%n", seconds, frames / seconds, s.meanEvaluations(), s.residual(),
                s.transferResidual(), s.accelerationRatio());
    }
}

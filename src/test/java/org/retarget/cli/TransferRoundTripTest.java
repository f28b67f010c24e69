package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

/**
 * The proof of item 7: {@code retarget IN --method transfer -o OUT} with no morphology change
 * writes, for every file of {@code cmu/} and {@code other/}, a file whose forward-kinematics
 * positions equal the input's within 1e-6 of the skeleton height on every frame and vertex.
 */
class TransferRoundTripTest {
    @TempDir
    Path dir;

    static Stream<Path> realFiles() {
        return SharedBvhData.parameters("cmu", "other");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("realFiles")
    void transferWithoutChangesReproducesEveryPosition(Path in) {
        SharedBvhData.assumePresent();
        Path out = dir.resolve("out.bvh");
        CommandRun run = CommandRun.of(in.toString(), "--method", "transfer", "-q", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        Motion a = BvhReader.read(in).motion();
        Motion b = BvhReader.read(out).motion();
        assertEquals(a.frameCount(), b.frameCount());
        assertEquals(a.frameTimeSeconds(), b.frameTimeSeconds());
        assertTrue(a.skeleton().sameTopology(b.skeleton()));
        double tolerance = 1e-6 * a.skeleton().height();
        double[] x = ForwardKinematics.positionsOfAllFrames(a);
        double[] y = ForwardKinematics.positionsOfAllFrames(b);
        assertEquals(x.length, y.length);
        double worst = 0;
        int worstAt = 0;
        for (int i = 0; i < x.length; i++) {
            double d = Math.abs(x[i] - y[i]);
            if (!(d <= worst)) {
                worst = d;
                worstAt = i;
            }
        }
        int perFrame = 3 * a.skeleton().vertexCount();
        assertTrue(worst <= tolerance, "frame " + (worstAt / perFrame + 1) + " vertex "
                + a.skeleton().name(worstAt % perFrame / 3) + " moved " + worst + " > " + tolerance);
    }
}

package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * read → write → read gives bit-identical doubles (motion values in radians, offsets, frame time)
 * and the same hierarchy, for every file of {@code cmu/} and {@code other/}, with the reader's
 * {@link BvhFile#valueDecimals()} and with the CLI default (at least 6 places).
 */
class BvhWriterRoundTripTest {

    static Stream<Path> realFiles() {
        return SharedBvhData.parameters("cmu", "other");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("realFiles")
    void everyValueSurvivesUnchanged(Path file) throws IOException {
        SharedBvhData.assumePresent();
        BvhFile first = BvhReader.read(file);
        for (int decimals : new int[] {first.valueDecimals(), Math.max(BvhWriter.DEFAULT_DECIMALS,
                first.valueDecimals())}) {
            Motion again = rewrite(first.motion(), decimals);
            assertBitIdentical(first.motion(), again);
        }
    }

    /**
     * What the CLI writes by default: the file's plain places (at least 6), the values written with
     * an exponent kept as their text; every value survives, each exponent text comes back as it was.
     */
    @ParameterizedTest(name = "{0}")
    @MethodSource("realFiles")
    void theFilesUsualPlacesAndItsExponentTextsKeepEveryValue(Path file) throws IOException {
        SharedBvhData.assumePresent();
        BvhFile first = BvhReader.read(file);
        StringWriter out = new StringWriter();
        BvhWriter.withDecimals(Math.max(BvhWriter.DEFAULT_DECIMALS, first.plainDecimals())).keeping(first)
                .write(first.motion(), out);
        BvhFile reread = BvhReader.parse("rewritten.bvh", out.toString());
        assertBitIdentical(first.motion(), reread.motion());
        assertTrue(reread.plainDecimals() <= Math.max(BvhWriter.DEFAULT_DECIMALS, first.plainDecimals()),
                "plain places " + reread.plainDecimals());
        ExponentValues a = first.exponentValues();
        ExponentValues b = reread.exponentValues();
        assertEquals(a.count(), b.count(), "values written with an exponent");
        for (int k = 0; k < a.count(); k++) {
            assertEquals(a.text(k), b.text(k));
        }
    }

    static Motion rewrite(Motion motion, int decimals) throws IOException {
        StringWriter out = new StringWriter();
        BvhWriter.withDecimals(decimals).write(motion, out);
        BvhFile reread = BvhReader.parse("rewritten.bvh", out.toString());
        // the one warning a written file may get again: its position channels read as added to the OFFSET
        assertEquals(java.util.List.of(), reread.warnings().stream()
                .filter(w -> !w.contains(PositionReading.ADDED)).toList());
        return reread.motion();
    }

    static void assertBitIdentical(Motion expected, Motion actual) {
        Skeleton a = expected.skeleton();
        Skeleton b = actual.skeleton();
        assertTrue(a.sameTopology(b), "names, parents, End Sites and channel lists");
        assertArrayEquals(a.offsets(), b.offsets(), "offsets");
        for (int v = 0; v < a.vertexCount(); v++) {
            assertEquals(a.positionsAddedToOffset(v), b.positionsAddedToOffset(v), "position reading of " + a.name(v));
        }
        assertEquals(Double.doubleToRawLongBits(expected.frameTimeSeconds()),
                Double.doubleToRawLongBits(actual.frameTimeSeconds()), "frame time");
        assertEquals(expected.frameCount(), actual.frameCount());
        double[] x = expected.values();
        double[] y = actual.values();
        for (int i = 0; i < x.length; i++) {
            if (Double.doubleToRawLongBits(x[i]) != Double.doubleToRawLongBits(y[i])) {
                int columns = a.channelCount();
                throw new AssertionError("frame " + (i / columns + 1) + " column " + (i % columns + 1) + ": "
                        + x[i] + " became " + y[i]);
            }
        }
    }
}

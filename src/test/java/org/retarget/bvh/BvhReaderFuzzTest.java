package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

/**
 * Mutation fuzzing of the reader: real files (small ones from {@code ../shared/data/bvh}, the test
 * fixtures when that folder is absent) are truncated, have bytes flipped, tokens duplicated or
 * dropped, lines deleted, duplicated or swapped, numbers replaced by extreme ones. Whatever comes
 * out, the reader either returns a consistent file or throws {@link BvhFormatException} with a
 * one-line message naming the file; nothing else escapes and nothing hangs (each case runs under a
 * generous preemptive timeout: a hang detector, not a timing assertion). The number of tries is
 * bounded so that the class runs in seconds.
 */
class BvhReaderFuzzTest {
    private static final List<byte[]> SEEDS = new ArrayList<>();
    /** Cases that read (possibly repaired) and cases that failed, to show the mutations bite. */
    private static final java.util.concurrent.atomic.AtomicInteger READ = new java.util.concurrent.atomic.AtomicInteger();
    private static final java.util.concurrent.atomic.AtomicInteger FAILED = new java.util.concurrent.atomic.AtomicInteger();
    private static final String[] EXTREMES = {"99999999999999999999", "2147483648", "-1", "1e999", "-1e-999",
        "NaN", "Infinity", "0x10", "1.0f", "", "{", "}", "{}", "End", "End Site", "JOINT", "ROOT", "MOTION",
        "HIERARCHY", "Frames:", "Frame Time:", "CHANNELS 6", "CHANNELS 0", "OFFSET", "\r", "\n", "\u00e9", "\u0000",
        "\t", "7", "-0", ".", "e", "+"};

    @BeforeContainer
    static void loadSeeds() {
        SEEDS.clear();
        Path root = SharedBvhData.ROOT;
        if (Files.isDirectory(root)) {
            for (Path p : SharedBvhData.files("edge", "other")) {
                try {
                    if (Files.size(p) <= 12_000) {
                        SEEDS.add(Files.readAllBytes(p));
                    }
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            }
        }
        SEEDS.add(BvhReaderMalformedTest.resource("/bvh/valid.bvh"));
        SEEDS.add(BvhReaderMalformedTest.resource("/bvh/golden/input.bvh"));
    }

    @Property(tries = 2500)
    void onlyTheReadersOwnErrorEscapes(@ForAll @IntRange(min = 0, max = 10_000) int seedPick,
            @ForAll @IntRange(min = 1, max = 6) int mutations, @ForAll long randomSeed) {
        byte[] seed = SEEDS.get(seedPick % SEEDS.size());
        Random random = new Random(randomSeed);
        byte[] bytes = seed;
        for (int m = 0; m < mutations; m++) {
            bytes = mutate(bytes, random);
        }
        byte[] input = bytes;
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> check(input));
    }

    private static void check(byte[] input) throws IOException {
        BvhFile read;
        try {
            read = BvhReader.parse("fuzz.bvh", input);
        } catch (BvhFormatException e) {
            assertTrue(e.getMessage().startsWith("fuzz.bvh:" + e.line() + ": "), e.getMessage());
            assertFalse(e.getMessage().contains("\n") || e.getMessage().contains("\r"), e.getMessage());
            assertTrue(e.line() >= 1, e.getMessage());
            FAILED.incrementAndGet();
            return;
        }
        READ.incrementAndGet();
        Motion motion = read.motion();
        assertEquals((long) motion.frameCount() * motion.skeleton().channelCount(), motion.values().length);
        for (double v : motion.values()) {
            assertTrue(Double.isFinite(v));
        }
        for (String w : read.warnings()) {
            assertTrue(w.startsWith("fuzz.bvh:"), w);
            assertFalse(w.contains("\n") || w.contains("\r"), w);
        }
        // what was read can be animated, written and read again
        if (motion.frameCount() > 0) {
            new ForwardKinematics(motion.skeleton()).compute(motion.frame(0));
        }
        StringWriter out = new StringWriter();
        BvhWriter.withDecimals(read.valueDecimals()).write(motion, out);
        BvhFile again = BvhReader.parse("again.bvh", out.toString());
        assertEquals(motion.frameCount(), again.motion().frameCount());
    }

    @AfterContainer
    static void bothOutcomesOccurred() {
        if (READ.get() + FAILED.get() >= 1000) {
            assertTrue(READ.get() > 50 && FAILED.get() > 50, "read " + READ + ", failed " + FAILED);
        }
    }

    static byte[] mutate(byte[] b, Random r) {
        if (b.length == 0) {
            return EXTREMES[r.nextInt(EXTREMES.length)].getBytes(StandardCharsets.UTF_8);
        }
        int kind = r.nextInt(9);
        int at = r.nextInt(b.length);
        switch (kind) {
            case 0 -> {
                return java.util.Arrays.copyOf(b, at);
            }
            case 1 -> {
                byte[] c = b.clone();
                int flips = 1 + r.nextInt(4);
                for (int k = 0; k < flips; k++) {
                    c[r.nextInt(c.length)] = r.nextBoolean() ? (byte) r.nextInt(256)
                            : (byte) "{}\n\r \t-+.eE0123456789:".charAt(r.nextInt(22));
                }
                return c;
            }
            case 2, 3 -> {
                int[] token = span(b, at, false);
                ByteArrayOutputStream o = new ByteArrayOutputStream(b.length + 64);
                o.write(b, 0, token[0]);
                if (kind == 2) {
                    // duplicate the token
                    o.write(b, token[0], token[1] - token[0]);
                    o.write(' ');
                    o.write(b, token[0], token[1] - token[0]);
                }
                o.write(b, token[1], b.length - token[1]);
                return o.toByteArray();
            }
            case 4, 5 -> {
                int[] line = span(b, at, true);
                ByteArrayOutputStream o = new ByteArrayOutputStream(b.length * 2);
                o.write(b, 0, line[0]);
                int copies = kind == 4 ? 0 : 1 + r.nextInt(r.nextInt(20) == 0 ? 2000 : 3);
                for (int k = 0; k <= copies && kind == 5; k++) {
                    o.write(b, line[0], line[1] - line[0]);
                }
                o.write(b, line[1], b.length - line[1]);
                return o.toByteArray();
            }
            case 6 -> {
                int[] one = span(b, at, true);
                int[] two = span(b, r.nextInt(b.length), true);
                if (two[0] < one[0]) {
                    int[] t = one;
                    one = two;
                    two = t;
                }
                if (two[0] < one[1]) {
                    return b;
                }
                ByteArrayOutputStream o = new ByteArrayOutputStream(b.length);
                o.write(b, 0, one[0]);
                o.write(b, two[0], two[1] - two[0]);
                o.write(b, one[1], two[0] - one[1]);
                o.write(b, one[0], one[1] - one[0]);
                o.write(b, two[1], b.length - two[1]);
                return o.toByteArray();
            }
            default -> {
                int[] token = span(b, at, false);
                byte[] extreme = EXTREMES[r.nextInt(EXTREMES.length)].getBytes(StandardCharsets.UTF_8);
                ByteArrayOutputStream o = new ByteArrayOutputStream(b.length + extreme.length);
                o.write(b, 0, token[0]);
                o.write(extreme, 0, extreme.length);
                o.write(b, token[1], b.length - token[1]);
                return o.toByteArray();
            }
        }
    }

    /** The token (or, with {@code line}, the line with its break) around {@code at}: [start, end). */
    private static int[] span(byte[] b, int at, boolean line) {
        int start = at;
        int end = at;
        while (start > 0 && !separator(b[start - 1], line)) {
            start--;
        }
        while (end < b.length && !separator(b[end], line)) {
            end++;
        }
        if (line && end < b.length) {
            end++;
        }
        return new int[] {start, end};
    }

    private static boolean separator(byte c, boolean line) {
        return c == '\n' || (!line && (c == ' ' || c == '\t' || c == '\r'));
    }
}

package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The readings of position channels below the root ({@link PositionReading}) on the hand-written
 * {@code bvh/position_channels_near_zero.bvh} (Spine: OFFSET 0 10 0, channels 0 and about 4e-5; LeftArm:
 * OFFSET 3 0 0 repeated in its channels, as Daz exports do) and on the shared MakeHuman T-pose.
 */
class PositionReadingTest {
    private static final String FIXTURE = "position_channels_near_zero.bvh";

    private static BvhFile fixture(PositionReading reading) {
        return BvhReader.parse(FIXTURE, BvhReaderMalformedTest.resource("/bvh/" + FIXTURE), reading);
    }

    /** World position of {@code joint} in frame {@code frame}, three numbers. */
    private static double[] position(Motion m, int frame, String joint) {
        int v = m.skeleton().indexOf(joint);
        double[] x = new ForwardKinematics(m.skeleton()).compute(m.frame(frame)).positions();
        return new double[] {x[3 * v], x[3 * v + 1], x[3 * v + 2]};
    }

    @Test
    void autoAddsTheChannelsNearZeroToTheOffsetAndWarnsOnce() {
        BvhFile file = fixture(PositionReading.AUTO);
        Skeleton s = file.motion().skeleton();
        assertTrue(s.positionsAddedToOffset(s.indexOf("Spine")));
        assertFalse(s.positionsAddedToOffset(s.indexOf("LeftArm")), "its channels repeat the OFFSET");
        assertFalse(s.positionsAddedToOffset(s.indexOf("Hips")), "a root's channels always replace");
        // the head stands on the spine's OFFSET: root y 1 + 10 + 5, not the collapsed 1 + 0 + 5
        assertEquals(16, position(file.motion(), 0, "Head")[1], 1e-12);
        assertEquals(15, distance(position(file.motion(), 1, "Hips"), position(file.motion(), 1, "Head")), 1e-4,
                "frame 2: the spine 10 + about 4e-5 long, turned with the root");
        assertEquals(List.of(FIXTURE + ":6: 1 joint below the root (Spine) has position channels near 0 in"
                + " every frame (at most 4.5e-06 of the OFFSET) and a non-zero OFFSET; read as added to the OFFSET, as"
                + " MakeHuman writes them (replacing it would collapse those bones)"), file.warnings());
    }

    @Test
    void replaceReadsEveryChannelAsTheTranslation() {
        BvhFile file = fixture(PositionReading.REPLACE);
        Skeleton s = file.motion().skeleton();
        for (int v = 0; v < s.vertexCount(); v++) {
            assertFalse(s.positionsAddedToOffset(v), s.name(v));
        }
        assertEquals(6, position(file.motion(), 0, "Head")[1], 1e-12, "the spine collapsed to its channels, 0");
        assertEquals(3, position(file.motion(), 0, "LeftArm")[0], 1e-12);
        assertEquals(List.of(), file.warnings());
    }

    @Test
    void addAddsEveryChannelBelowTheRoot() {
        BvhFile file = fixture(PositionReading.ADD);
        Skeleton s = file.motion().skeleton();
        assertTrue(s.positionsAddedToOffset(s.indexOf("Spine")));
        assertTrue(s.positionsAddedToOffset(s.indexOf("LeftArm")));
        assertFalse(s.positionsAddedToOffset(s.indexOf("Hips")));
        assertEquals(16, position(file.motion(), 0, "Head")[1], 1e-12);
        assertEquals(6, position(file.motion(), 0, "LeftArm")[0], 1e-12, "OFFSET 3 + channel 3");
        // the root is replaced: its channels put it at x 0.5 in frame 2 whatever its OFFSET
        assertEquals(0.5, position(file.motion(), 1, "Hips")[0], 1e-12);
        assertEquals(List.of(), file.warnings(), "asked for: nothing to warn about");
    }

    /** The CLI's writer writes the fixture back byte for byte under every reading (it is in the writer's form). */
    @Test
    void theWriterWritesWhatWasReadByteForByte() throws IOException {
        byte[] original = BvhReaderMalformedTest.resource("/bvh/" + FIXTURE);
        for (PositionReading reading : PositionReading.values()) {
            BvhFile file = fixture(reading);
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            BvhWriter.withDecimals(Math.max(BvhWriter.DEFAULT_DECIMALS, file.plainDecimals())).keeping(file)
                    .readBackBy(reading).write(file.motion(), out);
            assertEquals(new String(original, StandardCharsets.UTF_8), out.toString(StandardCharsets.UTF_8),
                    reading.toString());
        }
    }

    /** A two-joint file: Hips (6 channels) and Spine with {@code spineChannels}, OFFSET {@code offset}, one row. */
    private static String twoJoints(String offset, String row) {
        return "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 1 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation"
                + " Yrotation\n\tJOINT Spine\n\t{\n\t\tOFFSET " + offset + "\n\t\tCHANNELS 6 Xposition Yposition"
                + " Zposition Zrotation Xrotation Yrotation\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 5 0\n\t\t}\n\t}\n}\n"
                + "MOTION\nFrames: 1\nFrame Time: 0.04\n" + row + "\n";
    }

    /**
     * The file's own values of the channels read as added come back where translation and OFFSET are
     * unchanged, as the same doubles: {@code (o + p) − o} is not {@code p} for full-precision values
     * ({@code 1.2345678901234567 + 0.00012345678901234567} came back {@code …4947}; under {@code add},
     * {@code 3.3333333333333333} as {@code 3.333333333333333}), and {@code o + (−0)} is {@code o}.
     */
    @Test
    void unchangedAddedValuesComeBackAsTheFilesDoubles() throws IOException {
        String[][] cases = {
            {"auto", "0.1 1.2345678901234567 0.3", "0 1 0 0 0 0 0.00012345678901234567 0.00000123456789012345 0 0 0 0"},
            {"add", "0.1 1.2345678901234567 0.3", "0 1 0 0 0 0 0.7777777777777777 3.3333333333333333 0.123456789012345678 0 0 0"},
            {"auto", "0 10 0", "0 1 0 0 0 0 -0 0.00001 -0.000000 0 0 0"},
        };
        for (String[] c : cases) {
            PositionReading reading = PositionReading.valueOf(c[0].toUpperCase(java.util.Locale.ROOT));
            BvhFile file = BvhReader.parse("two.bvh", twoJoints(c[1], c[2]).getBytes(StandardCharsets.UTF_8), reading);
            int spine = file.motion().skeleton().indexOf("Spine");
            assertTrue(file.motion().skeleton().positionsAddedToOffset(spine), c[2]);
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            BvhWriter.withDecimals(Math.max(BvhWriter.DEFAULT_DECIMALS, file.plainDecimals())).keeping(file)
                    .readBackBy(reading).write(file.motion(), out);
            String rows = out.toString(StandardCharsets.UTF_8);
            rows = rows.substring(rows.indexOf("Frame Time"));
            BvhFile back = BvhReader.parse("back.bvh", out.toByteArray(), reading);
            String[] read = c[2].split(" ");
            String[] written = rows.substring(rows.indexOf('\n') + 1).trim().split(" ");
            for (int k = 6; k < 9; k++) {
                assertEquals(Double.doubleToRawLongBits(Double.parseDouble(read[k])),
                        Double.doubleToRawLongBits(Double.parseDouble(written[k])), c[2] + ": " + rows);
                assertEquals(Double.doubleToRawLongBits(file.motion().value(0, k)),
                        Double.doubleToRawLongBits(back.motion().value(0, k)), c[2]);
            }
        }
    }

    /**
     * MakeHuman's T-pose, one frame whose 143 six-channel joints below the root carry position channels
     * of at most 1.9e-4 of their OFFSET: replaced, the figure collapses to a few units around the root;
     * added (the default's reading), its frame spans the rest pose's height.
     */
    @Test
    void theMakeHumanTPoseIsNotCollapsed() {
        Path path = SharedBvhData.file("other/makehuman/mh_tpose.bvh");
        BvhFile auto = BvhReader.read(path);
        BvhFile replaced = BvhReader.read(path, PositionReading.REPLACE);
        Skeleton s = auto.motion().skeleton();
        int added = 0;
        for (int v = 0; v < s.vertexCount(); v++) {
            added += s.positionsAddedToOffset(v) ? 1 : 0;
        }
        assertEquals(143, added);
        double height = s.height();
        assertEquals(16.571, height, 1e-3);
        // the frame's arms are turned a little from the rest pose's: 16.92 across
        assertEquals(height, extent(auto.motion()), 0.05 * height, "the T-pose spans about its rest pose's height");
        assertTrue(extent(replaced.motion()) < 0.3 * height, "replaced: collapsed, extent " + extent(replaced.motion()));
        // docs/bad-input.md's row, exactly
        assertEquals(List.of(path + ":10: 143 joints below the root (upperleg01.R first) have position channels near"
                + " 0 in every frame (at most 0.00019 of the OFFSET) and a non-zero OFFSET; read as added to the"
                + " OFFSET, as MakeHuman writes them (replacing it would collapse those bones)"), auto.warnings());
    }

    private static double distance(double[] a, double[] b) {
        return Math.sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }

    /** The largest extent over the three axes of the figure in frame 0 (as {@link Skeleton#height} of the rest pose). */
    private static double extent(Motion m) {
        double[] x = new ForwardKinematics(m.skeleton()).compute(m.frame(0)).positions();
        double best = 0;
        for (int a = 0; a < 3; a++) {
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (int v = 0; v < m.skeleton().vertexCount(); v++) {
                lo = Math.min(lo, x[3 * v + a]);
                hi = Math.max(hi, x[3 * v + a]);
            }
            best = Math.max(best, hi - lo);
        }
        return best;
    }

    /**
     * Over every shared file, the joints {@link PositionReading#AUTO} reads as added: only MakeHuman's
     * T-pose has any (the other files with position channels below the root repeat the OFFSET in them,
     * or move the joint: ratios of at least 0.995).
     */
    @Test
    void autoAddsOnNoSharedFileButTheMakeHumanOne() {
        Map<String, Integer> addedJoints = new TreeMap<>();
        List<String> lines = new ArrayList<>();
        for (Path p : SharedBvhData.files("")) {
            Skeleton s;
            try {
                s = BvhReader.read(p).motion().skeleton();
            } catch (BvhFormatException e) {
                continue; // the malformed edge files
            }
            int count = 0;
            for (int v = 0; v < s.vertexCount(); v++) {
                count += s.positionsAddedToOffset(v) ? 1 : 0;
            }
            if (count > 0) {
                addedJoints.put(SharedBvhData.relative(p), count);
            }
            lines.add(SharedBvhData.relative(p));
        }
        assertTrue(lines.size() >= 100, lines.size() + " files read");
        assertEquals(Map.of("other/makehuman/mh_tpose.bvh", 143), addedJoints);
    }
}

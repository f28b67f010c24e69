package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** The reader on small inline texts: numbers, names, whitespace, layout, repairs. */
class BvhReaderTest {

    /** A one-joint file with one position channel, whose single frame holds {@code value}. */
    private static String oneValue(String value) {
        return "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Xposition\n}\nMOTION\nFrames: 1\n"
                + "Frame Time: 0.1\n" + value + "\n";
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "1.|1.0|0", "+1.0|1.0|1", ".5|0.5|1", "-.5|-0.5|1", "1e-05|1.0E-5|5", "1E+2|100.0|0", "-2.50e1|-25.0|1",
        "0.0000|0.0|4", "123.456789|123.456789|6", "1.55301e-18|1.55301E-18|23", "007|7.0|0",
        "0.12345678901234567890123|0.12345678901234568|23",
        "-0.12345678901234567890123|-0.12345678901234568|23", "12345678901234567890|1.2345678901234567E19|0",
        "1e-400|0.0|400", "0e99999|0.0|0"})
    void readsEveryDecimalNotation(String text, double expected, int places) {
        BvhFile f = BvhReader.parse("n.bvh", oneValue(text));
        assertEquals(expected, f.motion().value(0, 0));
        assertEquals(Math.min(places, BvhWriter.MAX_DECIMALS), f.valueDecimals());
    }

    @Test
    void negativeZeroStaysNegative() {
        assertEquals(Double.doubleToRawLongBits(-0.0),
                Double.doubleToRawLongBits(BvhReader.parse("z.bvh", oneValue("-0")).motion().value(0, 0)));
    }

    @ParameterizedTest
    @ValueSource(strings = {"NaN", "Infinity", "-Infinity", "inf", "0x10", "0x1p3", "1.0f", "1d", "1,5", "1e", "1e+",
        "-", "+", ".", "1.2.3", "--1", "+-1", "1e5.5", "١", "1_000", "e5"})
    void rejectsWhatIsNotADecimalNumber(String text) {
        BvhFormatException e = assertThrows(BvhFormatException.class, () -> BvhReader.parse("n.bvh", oneValue(text)));
        assertEquals("n.bvh:10: frame 1, value 1: expected a finite decimal number, found \"" + text + "\"",
                e.getMessage());
    }

    @Test
    void rotationsBecomeRadiansAndPositionsStay() {
        Motion m = BvhReader.parse("r.bvh", "HIERARCHY\nROOT A\n{\nOFFSET 1 2 3\nCHANNELS 2 Yposition Zrotation\n}\n"
                + "MOTION\nFrames: 1\nFrame Time: 0.5\n7.5 90\n").motion();
        assertEquals(7.5, m.value(0, 0));
        assertEquals(Math.toRadians(90), m.value(0, 1));
        assertEquals(0.5, m.frameTimeSeconds());
    }

    @Test
    void namesWithSpacesColonsDotsAndNonAscii() {
        String text = "HIERARCHY\nROOT mixamorig:Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
                + " JOINT Bip01 L Thigh\n {\n  OFFSET 1 0 0\n  CHANNELS 0\n"
                + "  JOINT Bone.001\t{\n   OFFSET 0 1 0\n   CHANNELS 1 Xrotation\n  }\n"
                + "  JOINT Cuisse_gauche_é {\n   OFFSET 0 2 0\n   CHANNELS 0\n  }\n }\n}\n"
                + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3 4\n";
        Skeleton s = BvhReader.parse("names.bvh", text.getBytes(StandardCharsets.UTF_8)).motion().skeleton();
        assertEquals(List.of("mixamorig:Hips", "Bip01 L Thigh", "Bone.001", "Cuisse_gauche_é"), s.jointNames());
        byte[] latin1 = text.getBytes(StandardCharsets.ISO_8859_1);
        assertEquals("Cuisse_gauche_é", BvhReader.parse("names.bvh", latin1).motion().skeleton().name(3));
    }

    @Test
    void bracesAnywhereTabsBlankLinesCrLfAndMixedLineEnds() {
        String text = "\uFEFFHIERARCHY\r\n\r\nROOT Hips{\r\n\tOFFSET\t0 0 0\r\tCHANNELS 3 Xposition Yposition Zposition"
                + "\n\n   JOINT Spine{ OFFSET 0 1 0\n CHANNELS 1 Zrotation End Site{OFFSET 0 2 0}}   \t \n}\r\n"
                + "MOTION\r\nFrames:2\r\nFrame Time:0.25  \r\n\r\n 1\t2 3 4 \r\n\n\t5 6 7 8";
        BvhFile f = BvhReader.parse("layout.bvh", text);
        Skeleton s = f.motion().skeleton();
        assertEquals(List.of("Hips", "Spine"), s.jointNames());
        assertEquals(3, s.vertexCount());
        assertTrue(s.isEndSite(2));
        assertEquals(2.0, s.offset(2, 1));
        assertEquals(0.25, f.motion().frameTimeSeconds());
        assertArrayEquals(new double[] {5, 6, 7, Math.toRadians(8)}, f.motion().frame(1));
        assertEquals(List.of(), f.warnings());
    }

    @Test
    void errorsCountLinesOverCrLfAndLoneCr() {
        String text = "HIERARCHY\r\nROOT A\r{\r\n OFFSET 0 0 x\n}";
        BvhFormatException e = assertThrows(BvhFormatException.class, () -> BvhReader.parse("lines.bvh", text));
        assertEquals("lines.bvh:4: expected 3 numbers after OFFSET of \"A\", found 2 numbers and then \"x\"",
                e.getMessage());
    }

    @Test
    void keywordsIgnoreCase() {
        BvhFile f = BvhReader.parse("case.bvh", "hierarchy\nroot A\n{\noffset 0 0 0\nchannels 1 xROTATION\n"
                + "end site\n{\noffset 0 1 0\n}\n}\nmotion\nframes: 1\nframe time: 0.1\n45\n");
        assertEquals(List.of(Channel.X_ROTATION), f.motion().skeleton().channels(0));
        assertEquals(2, f.motion().skeleton().vertexCount());
    }

    @Test
    void aNamedEndSiteLosesItsNameWithAWarning() {
        BvhFile f = BvhReader.parse("named.bvh", "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 0\n"
                + "End Site Head_end\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n");
        assertEquals("A_End", f.motion().skeleton().name(1));
        assertEquals(List.of("named.bvh:6: expected { after End Site, found the name \"Head_end\"; the name is dropped"),
                f.warnings());
    }

    @Test
    void endSiteMayDeclareZeroChannels() {
        BvhFile f = BvhReader.parse("e.bvh", "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 0\n"
                + "End Site\n{\nOFFSET 0 1 0\nCHANNELS 0\n}\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n");
        assertEquals(2, f.motion().skeleton().vertexCount());
        assertEquals(List.of(), f.warnings());
    }

    @Test
    void twoRootsInOneHierarchyAreAForest() {
        Skeleton s = BvhReader.parse("two.bvh", "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\n"
                + "ROOT B\n{\nOFFSET 1 0 0\nCHANNELS 1 Yposition\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n")
                .motion().skeleton();
        assertEquals(-1, s.parent(0));
        assertEquals(-1, s.parent(1));
        assertEquals(2, s.channelCount());
    }

    @Test
    void aHugeFramesCountIsRepairedWithoutAllocatingIt() {
        BvhFile f = BvhReader.parse("frames_huge.bvh", BvhReaderMalformedTest.resource("/bvh/frames_huge.bvh"));
        assertEquals(2, f.motion().frameCount());
        assertEquals(List.of("frames_huge.bvh:19: expected 2000000000 rows (Frames: 2000000000), found 2; "
                + "the 2 rows found are used"), f.warnings());
        BvhFile saturated = BvhReader.parse("s.bvh", oneValue("1").replace("Frames: 1", "Frames: 99999999999999999999"));
        assertEquals(1, saturated.motion().frameCount());
        assertEquals(1, saturated.warnings().size());
    }

    @Test
    void aFileWithoutFinalNewlineReadsItsLastRow() {
        BvhFile f = BvhReader.parse("nl.bvh", BvhReaderMalformedTest.resource("/bvh/no_final_newline.bvh"));
        assertEquals(2, f.motion().frameCount());
        assertEquals(Math.toRadians(2), f.motion().value(1, 0));
    }

    @Test
    void theValidFixtureReadsWithoutWarnings() {
        BvhFile f = BvhReader.parse("valid.bvh", BvhReaderMalformedTest.resource("/bvh/valid.bvh"));
        assertEquals(2, f.motion().frameCount());
        assertEquals(9, f.motion().skeleton().channelCount());
        assertEquals(List.of(), f.warnings());
        assertEquals(0, f.valueDecimals());
    }

    @Test
    void moreChannelNamesOnTheLineThanCounted() {
        BvhFormatException e = assertThrows(BvhFormatException.class, () -> BvhReader.parse("c.bvh",
                "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition Yposition Zposition\n}\n"));
        assertEquals("c.bvh:5: expected 1 channel name after CHANNELS 1 of \"A\", found 3", e.getMessage());
    }

    @Test
    void channelCountAboveSixFails() {
        BvhFormatException e = assertThrows(BvhFormatException.class, () -> BvhReader.parse("c.bvh",
                "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 7 Xposition\n}\n"));
        assertEquals("c.bvh:5: expected a channel count (0 to 6) after CHANNELS of \"A\", found \"7\"", e.getMessage());
    }

    /** Each body follows a HIERARCHY line; {@code /} stands for a line break. */
    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "ROOT A/OFFSET 0 0 0|3|expected { after ROOT A, found \"OFFSET\"",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/End Site/{/OFFSET 0 1 0/JOINT B/}/}|9"
            + "|expected } closing the End Site of \"A\", found \"JOINT\"",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/JOINT B/{/OFFSET 0 1 0/CHANNELS 0/}/|10"
            + "|expected } closing joint \"A\" (opened at line 2), found the end of the file",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/ROOT B/|6|expected JOINT, End Site or } in joint \"A\", found \"ROOT\"",
        "MOTION|2|expected ROOT, found \"MOTION\"",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/}/MOTION/Frame Time: 0.1|8|expected Frames: after MOTION, found \"Frame\"",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/}/MOTION/Frames: 1 2/|8|expected the end of the line after the frame "
            + "count, found \"2\"",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/}/MOTION/Frames:/|8|expected a frame count after Frames:, found nothing",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/}/MOTION/Frames: 0/Frame Time:  /|9"
            + "|expected a frame time after Frame Time:, found nothing",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/}/MOTION/Frames: 0/Frame Rate: 30/|9"
            + "|expected Frame Time: after Frames:, found \"Frame Rate:\"",
        "ROOT A/{/OFFSET 0 0 0/CHANNELS 0/}/MOTION/Frames: 0/Frame Time: 0.1 s/|9"
            + "|expected the end of the line after the frame time, found \"s\""})
    void structuralErrorsNameWhatWasExpected(String body, int line, String detail) {
        BvhFormatException e = assertThrows(BvhFormatException.class,
                () -> BvhReader.parse("s.bvh", "HIERARCHY\n" + body.replace('/', '\n')));
        assertEquals("s.bvh:" + line + ": " + detail, e.getMessage());
    }

    @Test
    void controlCharactersAreBlanks() {
        BvhFile f = BvhReader.parse("c.bvh", oneValue("\u0000 7 \u0001").replace("CHANNELS 1", "CHANNELS\u00001"));
        assertEquals(7.0, f.motion().value(0, 0));
    }

    @Test
    void readSkeletonAcceptsAHierarchyWithoutMotionAndSkipsTheRows() {
        String hierarchy = "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Xposition Yposition Zposition\n"
                + "\tEnd Site\n\t{\n\t\tOFFSET 0 1 0\n\t}\n}\n";
        org.retarget.skeleton.Skeleton s = BvhReader.parseSkeleton("rig.bvh",
                hierarchy.getBytes(java.nio.charset.StandardCharsets.UTF_8));
        assertEquals(2, s.vertexCount());
        assertEquals(1.0, s.offset(1, 1));
        // rows are not read, so even broken rows do not matter for the skeleton
        org.retarget.skeleton.Skeleton t = BvhReader.parseSkeleton("rig.bvh",
                (hierarchy + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n").getBytes(java.nio.charset.StandardCharsets.UTF_8));
        assertEquals(2, t.vertexCount());
        BvhFormatException e = org.junit.jupiter.api.Assertions.assertThrows(BvhFormatException.class,
                () -> BvhReader.parseSkeleton("rig.bvh", "HIERARCHY\n".getBytes(java.nio.charset.StandardCharsets.UTF_8)));
        assertEquals("rig.bvh:1: expected ROOT, found the end of the file", e.getMessage());
    }
}

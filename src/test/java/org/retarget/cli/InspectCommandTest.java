package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.retarget.bvh.SharedBvhData;

class InspectCommandTest {
    @TempDir
    Path dir;

    @Test
    void printsTreeFramesAndTiming() throws IOException {
        Path in = Fixtures.write(dir, "small.bvh", Fixtures.SMALL);
        CommandRun run = CommandRun.of("inspect", in.toString());
        assertEquals(0, run.exitCode(), run.err());
        String out = run.out();
        assertTrue(out.contains("frames      2\n"), out);
        assertTrue(out.contains("frame time  0.0333333 s (30 fps), duration 0.0667 s\n"), out);
        assertTrue(out.contains("vertices    6 joints, 3 End Sites, 21 channels per frame\n"), out);
        assertTrue(out.contains("hip height  9 "), out);
        assertTrue(out.contains("\n            - in the clip's poses (no sampled frame stands on feet along y)\n"), out);
        assertTrue(out.contains("\n      LeftShoulder  1 1 0  |1.4142|  Zrotation Yrotation Xrotation (ZYX)\n"), out);
        assertTrue(out.contains("\n          End Site LeftArm_End  3 0 0  |3|\n"), out);
        assertTrue(out.contains("\n  Hips  0 0 0  |0|  Xposition Yposition Zposition Zrotation Yrotation Xrotation (ZYX)\n"),
                out);
    }

    @Test
    void errorsNameTheFile() throws IOException {
        Path missing = dir.resolve("none.bvh");
        CommandRun run = CommandRun.of("inspect", missing.toString());
        assertEquals(4, run.exitCode());
        assertEquals("retarget: " + missing + ": no such file\n", run.err());
        Path bad = Fixtures.write(dir, "bad.bvh", "HIERARCHY\nROOT\n");
        CommandRun badRun = CommandRun.of("inspect", bad.toString());
        assertEquals(3, badRun.exitCode());
        assertTrue(badRun.err().startsWith("retarget: " + bad + ":"), badRun.err());
        CommandRun folder = CommandRun.of("inspect", dir.toString());
        assertEquals(2, folder.exitCode());
    }

    @Test
    void showsTheBonesOfEachGroupOnARealCmuFile() {
        Path file = SharedBvhData.file("cmu/01_01.bvh");
        CommandRun run = CommandRun.of("inspect", file.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("\n  shoulders   LeftShoulder→LeftArm, RightShoulder→RightArm\n"), run.out());
        assertTrue(run.out().contains("\n  thighs      LeftUpLeg→LeftLeg, RightUpLeg→RightLeg\n"), run.out());
        assertTrue(run.out().contains("frames      2752\nframe time  0.0083333 s (120.0005 fps), duration 22.9332 s\n"), run.out());
        assertTrue(run.out().contains("\nhip height  16.289 (Hips above the lowest point of the rest pose along y)\n"
                + "            16.8764 in the clip's poses (median of the sampled frames where it stands, as"
                + " --root-translation scale measures)\n"), run.out());
        assertTrue(run.out().contains("\n  spine       Hips→LowerBack, LowerBack→Spine, Spine→Spine1\n"), run.out());
        assertTrue(run.out().contains("\n  all         37 bones: every OFFSET but the root's\n"), run.out());
        assertFalse(run.out().contains("is in no group"), run.out());
    }

    /**
     * Below a still {@code joint_Root} at the floor's origin the translation is on {@code Hips}: the hip
     * height is that of Hips (not of the root, 0.0125 above the toes, or 0 where the rest pose lies), in
     * the rest pose and in the clip's poses (where the lying rest pose's 6.47 stands at 85.39), and
     * {@code joint_Root → Hips}, whose OFFSET the translation replaces, is in no group.
     */
    @ParameterizedTest
    @CsvSource({"edge/channel_count/bvhio_test_root3channels.bvh, 1.1402, 1.0298",
        "other/bvhio/bvhio_file2_jointRoot_6ch.bvh, 6.4694, 85.3928"})
    void theTranslatedJointGivesTheHipHeightAndItsOffsetIsInNoGroup(String file, String hipHeight, String inPoses) {
        CommandRun run = CommandRun.of("inspect", SharedBvhData.file(file).toString());
        assertEquals(0, run.exitCode(), run.err());
        String out = run.out();
        assertTrue(out.contains("\nhip height  " + hipHeight + " (Hips, which carries the translation, above the lowest point"
                + " of its subtree in the rest pose along y)\n            " + inPoses + " in the clip's poses"), out);
        assertTrue(out.contains("\n  spine       Hips→Spine, Spine→Chest\n"), out);
        assertTrue(out.contains("\n  all         25 bones: every OFFSET but the root's and joint_Root→Hips\n"), out);
        assertTrue(out.contains("\n  (joint_Root→Hips is in no group: scaling it changes nothing, Hips is placed by its"
                + " position channels, the clip's translation)\n"), out);
    }
}

package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** {@code retarget map} and {@code --target-skeleton} onto another rig, end to end on shared files. */
class CrossRigCommandTest {
    private static final Path CLIP = Path.of("testdata/demo_contact.bvh");

    @TempDir
    Path dir;

    private static Path rig(String file) {
        Path p = SharedBvhData.file(file);
        return p;
    }

    @Test
    void outputHasTheCharactersHierarchyAndTheClipsFrames() throws IOException {
        Path character = rig("other/rokoko/animdrawings_rokoko_jesse_dance.bvh");
        for (String method : List.of("transfer", "dgp")) {
            Path out = dir.resolve(method + ".bvh");
            CommandRun run = CommandRun.of(CLIP.toString(), "--target-skeleton", character.toString(), "--method",
                    method, "-q", "-o", out.toString());
            assertEquals(0, run.exitCode(), run.err());
            Skeleton rig = BvhReader.readSkeleton(character);
            Motion written = BvhReader.read(out).motion();
            Motion clip = BvhReader.read(CLIP).motion();
            assertTrue(Correspondence.sameTree(rig, written.skeleton()), method);
            assertArrayEquals(rig.offsets(), written.skeleton().offsets(), 0.0, method);
            for (int v = 0; v < rig.vertexCount(); v++) {
                assertEquals(rig.channels(v), written.skeleton().channels(v), rig.name(v));
            }
            assertEquals(clip.frameCount(), written.frameCount());
            assertEquals(clip.frameTimeSeconds(), written.frameTimeSeconds(), 1e-12);
        }
    }

    @Test
    void mapPrintsOneLinePerCharacterVertexAndAnEditedCopyDrivesTheRun() throws IOException {
        Path character = rig("other/lafan1/bvhio_file1_lafan1.bvh");
        CommandRun map = CommandRun.of("map", CLIP.toString(), character.toString());
        assertEquals(0, map.exitCode(), map.err());
        Skeleton rig = BvhReader.readSkeleton(character);
        List<String> lines = map.out().lines().filter(l -> !l.startsWith("#")).toList();
        assertEquals(rig.vertexCount(), lines.size());
        assertTrue(lines.contains("LeftForeArm\tLeftForeArm"), map.out());
        assertTrue(map.out().contains("# landmark left-forearm: LeftForeArm\nLeftForeArm\tLeftForeArm\n"));

        Path file = dir.resolve("map.tsv");
        assertEquals(0, CommandRun.of("map", CLIP.toString(), character.toString(), "-o", file.toString()).exitCode());
        assertEquals(map.out(), Files.readString(file));
        // unmap the left hand by hand: the run still works (a deliberate '-')
        Files.writeString(file, Files.readString(file).replace("LeftHand\tLeftHand\n", "LeftHand\t-\n"));
        Path out = dir.resolve("out.bvh");
        CommandRun run = CommandRun.of(CLIP.toString(), "--target-skeleton", character.toString(), "--map",
                file.toString(), "--method", "transfer", "-q", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());

        Files.writeString(file, "Hips\tHips\nLeftHand LeftHand\n");
        CommandRun bad = CommandRun.of(CLIP.toString(), "--target-skeleton", character.toString(), "--map",
                file.toString(), "-o", out.toString());
        assertEquals(3, bad.exitCode());
        assertEquals("retarget: " + file + ":2: expected TARGET<TAB>SOURCE (a joint of the character, a tab, a joint"
                + " of the clip or -), found \"LeftHand LeftHand\"\n", bad.err());

        CommandRun noRig = CommandRun.of(CLIP.toString(), "--map", file.toString(), "-o", out.toString());
        assertEquals(2, noRig.exitCode());
        assertEquals("retarget: --map needs --target-skeleton CHARACTER.bvh\n", noRig.err());
    }

    @Test
    void batchRetargetsALibraryOntoOneCharacter() throws IOException {
        Path character = rig("other/mocopi/mcp_persor_jump.bvh");
        Path lib = dir.resolve("lib");
        Files.createDirectories(lib);
        Files.copy(CLIP, lib.resolve("a.bvh"));
        Files.writeString(lib.resolve("broken.bvh"), "HIERARCHY\nROOT Hips\n{\n");
        Path out = dir.resolve("out");
        CommandRun run = CommandRun.of(lib.toString(), "-d", out.toString(), "--target-skeleton", character.toString(),
                "--scale", "arms=1.1", "--method", "transfer", "--jobs", "1", "-q");
        assertEquals(5, run.exitCode(), run.err());
        Skeleton written = BvhReader.read(out.resolve("a.bvh")).motion().skeleton();
        Skeleton rig = BvhReader.readSkeleton(character);
        assertTrue(Correspondence.sameTree(rig, written));
        int forearm = rig.indexOf("l_low_arm");
        assertEquals(1.1 * rig.boneLength(forearm), written.boneLength(forearm), 1e-9);
    }

    @Test
    void oneTreeOptionsOntoAnotherRigAreWarnedOnceAsDoingNothing() throws IOException {
        Path character = rig("other/rokoko/animdrawings_rokoko_jesse_dance.bvh");
        Path clip = SharedBvhData.file("cmu/01_02_25frames.bvh");
        CommandRun run = CommandRun.of(clip.toString(), "--target-skeleton", character.toString(), "--contact-weight",
                "50", "--posture-weight", "2", "--no-clip-floor", "-o", dir.resolve("one.bvh").toString());
        assertEquals(0, run.exitCode(), run.err());
        String warning = "retarget: warning: --contact-weight, --posture-weight and --clip-floor do nothing onto another rig"
                + " (--target-skeleton " + character + "): dgp uses them on one skeleton tree only\n";
        assertTrue(run.err().startsWith(warning), run.err());

        Path lib = dir.resolve("lib");
        Files.createDirectories(lib);
        Files.copy(clip, lib.resolve("a.bvh"));
        Files.copy(clip, lib.resolve("b.bvh"));
        CommandRun batch = CommandRun.of(lib.toString(), "-d", dir.resolve("out").toString(), "--target-skeleton",
                character.toString(), "--contact-weight", "50", "--jobs", "2");
        assertEquals(0, batch.exitCode(), batch.err());
        assertEquals(1, batch.err().split("do(es)? nothing onto another rig", -1).length - 1, batch.err());

        CommandRun sameRig = CommandRun.of(clip.toString(), "--target-skeleton", clip.toString(), "--scale",
                "arms=1.2", "--contact-weight", "50", "-q", "-o", dir.resolve("same.bvh").toString());
        assertEquals(0, sameRig.exitCode(), sameRig.err());
        assertEquals("", sameRig.err());
        CommandRun quiet = CommandRun.of(clip.toString(), "--target-skeleton", character.toString(), "--contact-weight",
                "50", "-q", "-o", dir.resolve("quiet.bvh").toString());
        assertEquals("", quiet.err());
    }

    @Test
    void aRigWithTheClipsNamesButOtherChannelOrdersKeepsItsChannels() throws IOException {
        String demo = Files.readString(CLIP);
        String reordered = demo.replace("Zrotation Yrotation Xrotation", "Xrotation Zrotation Yrotation");
        Assumptions.assumeTrue(!reordered.equals(demo), "the demo clip has no ZYX joints");
        Path rig = dir.resolve("reordered.bvh");
        Files.writeString(rig, reordered.substring(0, reordered.indexOf("MOTION")));
        Path out = dir.resolve("out.bvh");
        CommandRun run = CommandRun.of(CLIP.toString(), "--target-skeleton", rig.toString(), "--method", "transfer",
                "-q", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        Skeleton written = BvhReader.read(out).motion().skeleton();
        Skeleton wanted = BvhReader.readSkeleton(rig);
        for (int v = 0; v < wanted.vertexCount(); v++) {
            assertEquals(wanted.channels(v), written.channels(v), wanted.name(v));
        }
        // and the pose is the clip's, within 1e-6 of the height
        double[] a = org.retarget.skeleton.ForwardKinematics.positionsOfAllFrames(BvhReader.read(CLIP).motion());
        double[] b = org.retarget.skeleton.ForwardKinematics.positionsOfAllFrames(BvhReader.read(out).motion());
        double worst = 0;
        for (int i = 0; i < a.length; i++) {
            worst = Math.max(worst, Math.abs(a[i] - b[i]));
        }
        assertTrue(worst < 1e-6 * wanted.height(), "worst " + worst);
    }

    @Test
    void aRigWithNothingHumanoidIsRefusedWithTheFix() throws IOException {
        Path rig = dir.resolve("chain.bvh");
        Files.writeString(rig, "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition"
                + " Zrotation Xrotation Yrotation\n JOINT B\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation"
                + " Yrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n");
        CommandRun run = CommandRun.of(CLIP.toString(), "--target-skeleton", rig.toString(), "-o",
                dir.resolve("out.bvh").toString());
        assertEquals(2, run.exitCode(), run.err());
        assertTrue(run.err().startsWith("retarget: --target-skeleton " + rig + ": only 0 of the character's 3 joints"
                + " and End Sites correspond to the clip's: is it a humanoid rig?"), run.err());
        // the command line, not the skeleton layer, names the command and option that fix it
        assertTrue(run.err().strip().endsWith("Write the correspondence with 'retarget map CLIP.bvh CHARACTER.bvh"
                + " -o map.tsv' and pass --map"), run.err());
        assertEquals(1, run.err().lines().count());
    }

    @Test
    void mapFilesMayHaveAByteOrderMarkTrailingTabsAndCommentsAfterATab() throws IOException {
        Path character = rig("other/lafan1/bvhio_file1_lafan1.bvh");
        Path file = dir.resolve("map.tsv");
        assertEquals(0, CommandRun.of("map", CLIP.toString(), character.toString(), "-o", file.toString()).exitCode());
        String text = Files.readString(file).replace("LeftHand\tLeftHand\n", "LeftHand\tLeftHand\t\t# wrist\n");
        Files.writeString(file, "\uFEFF" + text);
        CommandRun run = CommandRun.of("map", CLIP.toString(), character.toString(), "--map", file.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("LeftHand\tLeftHand\n"), run.out());
    }
}

package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class RetargetCommandTest {
    @TempDir
    Path dir;

    private Path small() throws IOException {
        return Fixtures.write(dir, "small.bvh", Fixtures.SMALL);
    }

    @Test
    void dgpWorksOnAFileWithRepeatedJointNames() throws IOException {
        // LeftUpLeg renamed LeftArm: two joints of that name under different parents (the reader warns)
        Path in = Fixtures.write(dir, "twice.bvh", Fixtures.SMALL.replace("JOINT LeftUpLeg", "JOINT LeftArm"));
        Path out = dir.resolve("out.bvh");
        CommandRun run = CommandRun.of(in.toString(), "-o", out.toString(), "--scale", "LeftShoulder=1.5", "-q");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.err().contains("expected unique joint names, found \"LeftArm\" 2 times"), run.err());
        assertFalse(run.err().contains("the target skeleton"), run.err());
        assertTrue(Files.readString(out).contains("JOINT LeftArm"));
        CommandRun onto = CommandRun.of(in.toString(), "-o", out.toString(), "--target-skeleton", in.toString(), "-q");
        assertEquals(0, onto.exitCode(), onto.err());
    }

    @Test
    void aLyingRestPoseIsNotSentToAnotherUpAxis() throws IOException {
        // LaFAN1 is y-up; its rest pose lies, so no axis gives a standing rest hip height (z gave 8.7 %).
        // Along y the clip stands in its poses, whose hip heights scale it: no warning. Along z it
        // does not: the rest poses' ratio is doubtful, and no other axis is suggested.
        Path lafan = SharedBvhData.file("other/lafan1/bvhio_file1_lafan1.bvh");
        Path clip = dir.resolve("lafan.bvh");
        Files.write(clip, String.join("\n", Files.readAllLines(lafan).subList(0, 200)).replaceFirst("Frames: \\d+",
                "Frames: " + (200 - Files.readAllLines(lafan).indexOf("MOTION") - 3)).getBytes());
        CommandRun standing = CommandRun.of(clip.toString(), "-o", dir.resolve("out.bvh").toString(), "--method",
                "transfer", "--scale", "legs=1.2", "--root-translation", "scale");
        assertEquals(0, standing.exitCode(), standing.err());
        assertFalse(standing.err().contains("warning: " + clip), standing.err());
        CommandRun run = CommandRun.of(clip.toString(), "-o", dir.resolve("out.bvh").toString(), "--method",
                "transfer", "--scale", "legs=1.2", "--root-translation", "scale", "--up-axis", "z");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.err().contains("the rest pose stands along no axis (it lies, as in LaFAN1 or Rokoko files):"
                + " keep --root-translation copy"), run.err());
        assertFalse(run.err().contains("check --up-axis"), run.err());
    }

    @Test
    void missingFileIsAnIoErrorNamingIt() {
        Path missing = dir.resolve("nothere.bvh");
        CommandRun run = CommandRun.of(missing.toString(), "-o", dir.resolve("out.bvh").toString());
        assertEquals(4, run.exitCode());
        assertEquals("retarget: " + missing + ": no such file\n", run.err());
    }

    @Test
    void folderIsAUsageError() {
        CommandRun run = CommandRun.of(dir.toString(), "-o", dir.resolve("out.bvh").toString());
        assertEquals(2, run.exitCode());
        assertEquals("retarget: " + dir + ": is a folder, expected a .bvh file\n", run.err());
    }

    @Test
    void badBvhIsBadInputWithFileAndLineAndNoStackTrace() throws IOException {
        Path bad = Fixtures.write(dir, "bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n");
        CommandRun run = CommandRun.of(bad.toString(), "-o", dir.resolve("out.bvh").toString());
        assertEquals(3, run.exitCode());
        assertTrue(run.err().startsWith("retarget: " + bad + ":4: "), run.err());
        assertEquals(1, run.err().lines().count(), run.err());
        assertFalse(Files.exists(dir.resolve("out.bvh")));
    }

    @Test
    void verboseAddsTheStackTrace() throws IOException {
        Path bad = Fixtures.write(dir, "bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n");
        CommandRun run = CommandRun.of(bad.toString(), "-o", dir.resolve("out.bvh").toString(), "--verbose");
        assertEquals(3, run.exitCode());
        assertTrue(run.err().contains("\tat org.retarget.bvh."), run.err());
    }

    @Test
    void unknownScaleNameListsTheJoints() throws IOException {
        CommandRun run = CommandRun.of(small().toString(), "--scale", "Shoulder=0.7", "-o",
                dir.resolve("out.bvh").toString());
        assertEquals(2, run.exitCode());
        assertEquals("retarget: --scale Shoulder=0.7: no joint or bone group named \"Shoulder\"; joints are"
                + " Hips, Chest, LeftShoulder, LeftArm, Head, LeftUpLeg; bone groups are shoulders, upper-arms,"
                + " forearms, hands, arms, thighs, shins, feet, legs, spine, neck, head, all (resolving here: head,"
                + " all)\n", run.err());
        assertEquals(1, run.err().lines().count());
    }

    /**
     * Below a still {@code joint_Root} the position channels of the translated {@code Hips} replace its
     * OFFSET: a {@code --scale} that reaches only {@code joint_Root → Hips} is refused like an unknown
     * name, in one line, and nothing is written; {@code spine} reaches other bones too, and the output
     * keeps that OFFSET.
     */
    @Test
    void aScaleOfTheTranslatedJointsOffsetAloneIsRefused() {
        Path in = SharedBvhData.file("edge/channel_count/bvhio_test_root3channels.bvh");
        Path out = dir.resolve("out.bvh");
        for (String spec : List.of("joint_Root=1.2", "joint_*=1.2")) {
            CommandRun run = CommandRun.of(in.toString(), "--method", "transfer", "--scale", spec, "-o", out.toString());
            assertEquals(2, run.exitCode(), run.err());
            assertEquals("retarget: --scale " + spec + ": its one bone joint_Root→Hips changes nothing: Hips is placed"
                    + " by its position channels, the clip's translation (--root-translation scale scales that)\n",
                    run.err());
            assertFalse(Files.exists(out));
        }
        CommandRun spine = CommandRun.of(in.toString(), "--method", "transfer", "--scale", "spine=1.2", "-o", out.toString(),
                "-q");
        assertEquals(0, spine.exitCode(), spine.err());
        Skeleton before = BvhReader.read(in).motion().skeleton();
        Skeleton after = BvhReader.read(out).motion().skeleton();
        int hips = before.indexOf("Hips");
        int chest = before.indexOf("Chest");
        for (int a = 0; a < 3; a++) {
            assertEquals(before.offset(hips, a), after.offset(hips, a), "Hips");
            assertEquals(1.2 * before.offset(chest, a), after.offset(chest, a), 1e-12, "Chest");
        }
    }

    @Test
    void badFactorIsAUsageError() throws IOException {
        CommandRun run = CommandRun.of(small().toString(), "--scale", "LeftShoulder=-2", "-o",
                dir.resolve("out.bvh").toString());
        assertEquals(2, run.exitCode());
        assertEquals("retarget: --scale: the factor in \"LeftShoulder=-2\" must be a number from 1e-6 to 1e6, was \"-2\"\n",
                run.err());
        CommandRun noEquals = CommandRun.of(small().toString(), "--scale", "LeftShoulder", "-o",
                dir.resolve("out.bvh").toString());
        assertEquals(2, noEquals.exitCode());
        assertEquals("retarget: --scale: expected NAME=FACTOR (e.g. shoulders=0.7), was \"LeftShoulder\"\n",
                noEquals.err());
    }

    @Test
    void outputMayNotBeTheInput() throws IOException {
        Path in = small();
        byte[] before = Files.readAllBytes(in);
        CommandRun run = CommandRun.of(in.toString(), "-o", in.toString());
        assertEquals(2, run.exitCode());
        assertEquals("retarget: --output " + in + " is the input file; choose another name\n", run.err());
        assertArrayEquals(before, Files.readAllBytes(in));
        CommandRun other = CommandRun.of(in.toString(), "-o", dir.resolve(".").resolve("small.bvh").toString());
        assertEquals(2, other.exitCode());
    }

    @Test
    void dgpIsTheDefaultMethod() throws IOException {
        Path out = dir.resolve("o.bvh");
        CommandRun run = CommandRun.of(small().toString(), "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.err().contains("dgp: relative residual"), run.err());
        assertTrue(run.err().endsWith("retarget: wrote " + out + " (2 frames, method dgp)\n"), run.err());
    }

    @Test
    void badOptionValuesAreOneLineUsageErrors() throws IOException {
        String in = small().toString();
        String out = dir.resolve("o.bvh").toString();
        CommandRun method = CommandRun.of(in, "--method", "magic", "-o", out);
        assertEquals(2, method.exitCode());
        assertEquals("retarget: Invalid value for option '--method': expected transfer or dgp, was 'magic'\n",
                method.err());
        CommandRun decimals = CommandRun.of(in, "--decimals", "341", "-o", out);
        assertEquals(2, decimals.exitCode());
        assertEquals("retarget: --decimals must be between 0 and 340, was 341\n", decimals.err());
        CommandRun unknown = CommandRun.of(in, "--scal", "x=1", "-o", out);
        assertEquals(2, unknown.exitCode());
        assertEquals(1, unknown.err().lines().count(), unknown.err());
        assertTrue(unknown.err().startsWith("retarget: Unknown option: '--scal'"), unknown.err());
        CommandRun root = CommandRun.of(in, "--root-translation", "move", "-o", out);
        assertEquals("retarget: Invalid value for option '--root-translation': expected copy or scale, was 'move'\n",
                root.err());
        CommandRun two = CommandRun.of(in, in, "-o", out);
        assertEquals(2, two.exitCode());
        assertEquals("retarget: -o takes exactly one input, got 2\n", two.err());
        CommandRun none = CommandRun.of(in);
        assertEquals(2, none.exitCode());
        assertEquals("retarget: missing -o OUT.bvh or -d OUTDIR (see retarget --help)\n", none.err());
    }

    @Test
    void transferWithoutEditsKeepsEveryValue() throws IOException {
        Path out = dir.resolve("sub/out.bvh");
        CommandRun run = CommandRun.of(small().toString(), "--method", "transfer", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertEquals("retarget: warning: no --scale or --target-skeleton: the output is the input's motion on its own"
                + " skeleton (a rewritten copy)\nretarget: wrote " + out + " (2 frames, method transfer)\n", run.err());
        Motion a = BvhReader.read(small()).motion();
        Motion b = BvhReader.read(out).motion();
        assertArrayEquals(a.values(), b.values(), 0.0);
        assertArrayEquals(a.skeleton().offsets(), b.skeleton().offsets(), 0.0);
        assertEquals(a.frameTimeSeconds(), b.frameTimeSeconds(), 0.0);
    }

    @Test
    void scalingAJointScalesTheBonesStartingThere() throws IOException {
        Path out = dir.resolve("out.bvh");
        CommandRun run = CommandRun.of(small().toString(), "--method", "transfer", "--scale", "LeftShoulder=0.5",
                "--scale", "Chest=2", "-q", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertEquals("", run.err());
        Skeleton a = BvhReader.read(small()).motion().skeleton();
        Skeleton b = BvhReader.read(out).motion().skeleton();
        for (int v = 0; v < a.vertexCount(); v++) {
            double f = switch (a.name(v)) {
                case "LeftArm" -> 0.5;
                case "LeftShoulder", "Head" -> 2;
                default -> 1;
            };
            for (int k = 0; k < 3; k++) {
                assertEquals(f * a.offset(v, k), b.offset(v, k), 1e-12, a.name(v));
            }
        }
        assertArrayEquals(BvhReader.read(small()).motion().values(), BvhReader.read(out).motion().values(), 0.0);
    }

    @Test
    void rootTranslationScaleUsesTheHipHeightRatio() throws IOException {
        Path out = dir.resolve("out.bvh");
        // The rest pose's lowest point is the leg's End Site at y = -9: hip height 9; LeftUpLeg=0.5 halves
        // the End Site's offset: lowest point -5, hip height 5.
        CommandRun run = CommandRun.of(small().toString(), "--scale", "LeftUpLeg=0.5", "--root-translation", "scale",
                "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        Motion b = BvhReader.read(out).motion();
        double ratio = 5.0 / 9.0;
        assertEquals(0.5, b.value(0, 0), 1e-9);
        assertEquals(9 * ratio, b.value(0, 1), 1e-6);
        assertEquals(-1.25, b.value(0, 2), 1e-9);
        assertEquals(0.5 + 0.25 * ratio, b.value(1, 0), 1e-6);
        assertEquals(9.5 * ratio, b.value(1, 1), 1e-6);
        assertEquals(-1.25 - 0.25 * ratio, b.value(1, 2), 1e-6);
    }

    @Test
    void targetSkeletonTakesOffsetsByName() throws IOException {
        String other = Fixtures.SMALL.replace("OFFSET 2 0 0", "OFFSET 4 0 0").replace("OFFSET 0 -8 0", "OFFSET 0 -6 0");
        Path otherFile = Fixtures.write(dir, "other.bvh", other);
        Path out = dir.resolve("out.bvh");
        CommandRun run = CommandRun.of(small().toString(), "--target-skeleton", otherFile.toString(), "-o",
                out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertArrayEquals(BvhReader.read(otherFile).motion().skeleton().offsets(),
                BvhReader.read(out).motion().skeleton().offsets(), 0.0);

        // another name for the head is another rig: its own hierarchy, the head found by name
        Path renamed = Fixtures.write(dir, "renamed.bvh", Fixtures.SMALL.replace("JOINT Head", "JOINT Skull"));
        CommandRun acrossRigs = CommandRun.of(small().toString(), "--target-skeleton", renamed.toString(), "-o",
                out.toString());
        assertEquals(0, acrossRigs.exitCode(), acrossRigs.err());
        assertTrue(BvhReader.read(out).motion().skeleton().contains("Skull"));

        // a clip whose head cannot be recognised cannot drive the character's head
        Path kopf = Fixtures.write(dir, "kopf.bvh", Fixtures.SMALL.replace("JOINT Head", "JOINT Kopf"));
        CommandRun bad = CommandRun.of(kopf.toString(), "--target-skeleton", small().toString(), "-o",
                out.toString());
        assertEquals(2, bad.exitCode());
        assertEquals("retarget: --target-skeleton " + small() + ": no joint of the clip was found for the character's"
                + " pelvis Hips, head Head; write the correspondence with 'retarget map CLIP.bvh CHARACTER.bvh -o map.tsv', fill in"
                + " the clip joints, and pass --map map.tsv\n", bad.err());
    }

    @Test
    void targetSkeletonMayBeAHierarchyWithoutMotion() throws IOException {
        String other = Fixtures.SMALL.replace("OFFSET 2 0 0", "OFFSET 4 0 0");
        String rigOnly = other.substring(0, other.indexOf("MOTION"));
        Path rigFile = Fixtures.write(dir, "rig.bvh", rigOnly);
        Path out = dir.resolve("out.bvh");
        CommandRun run = CommandRun.of(small().toString(), "--method", "transfer", "--target-skeleton",
                rigFile.toString(), "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertArrayEquals(BvhReader.readSkeleton(rigFile).offsets(),
                BvhReader.read(out).motion().skeleton().offsets(), 0.0);
        // the input itself must still have motion
        CommandRun noMotion = CommandRun.of(rigFile.toString(), "-o", dir.resolve("x.bvh").toString());
        assertEquals(3, noMotion.exitCode());
    }

    @Test
    void helpListsEveryOptionAndTheExitCodes() {
        CommandRun run = CommandRun.of("--help");
        assertEquals(0, run.exitCode());
        for (String option : new String[] {"--output", "--method", "--scale", "--target-skeleton",
            "--root-translation", "--up-axis", "--decimals", "--verbose", "--quiet", "--version", "inspect"}) {
            assertTrue(run.out().contains(option), option);
        }
        for (ExitCode c : ExitCode.values()) {
            assertTrue(run.out().contains("  " + c.code() + "   " + c.meaning()), c.name());
        }
    }

    /** The hip-height failure of the pipeline reaches the user with the options that cause and fix it. */
    @Test
    void scalingTheRootOfARigStandingOnItsRootNamesTheOptions() throws IOException {
        Path in = Fixtures.write(dir, "up.bvh", "HIERARCHY\nROOT Root\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition"
                + " Yposition Zposition Zrotation Xrotation Yrotation\n JOINT Mid\n {\n  OFFSET 0 2 0\n  CHANNELS 3"
                + " Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 3 0\n  }\n }\n}\nMOTION\nFrames: 1\n"
                + "Frame Time: 0.01\n0 0 0 0 0 0 0 0 0\n");
        CommandRun run = CommandRun.of(in.toString(), "--method", "transfer", "--scale", "Mid=2", "--root-translation",
                "scale", "-q", "-o", dir.resolve("out.bvh").toString());
        assertEquals(new CommandRun(2, "", "retarget: " + in + ": --root-translation scale: Root is not above the"
                + " lowest point of the rest pose along y (hip height 0.0); the rest pose stands along no axis: use"
                + " --root-translation copy\n"), run);
    }

    @Test
    void versionPrintsOneLine() {
        CommandRun run = CommandRun.of("--version");
        assertEquals(0, run.exitCode());
        assertTrue(run.out().startsWith("retarget "), run.out());
    }

    @Test
    void targetSkeletonFromAnotherRealFile() throws IOException {
        Path data = SharedBvhData.file("cmu");
        Path in = data.resolve("variants/131_01_max.bvh");
        Path metres = data.resolve("variants/scaled_131_01_max.bvh");
        Path out = dir.resolve("metres.bvh");
        CommandRun run = CommandRun.of(in.toString(), "--method", "transfer", "--target-skeleton", metres.toString(),
                "--root-translation", "scale", "-q", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        Skeleton target = BvhReader.read(metres).motion().skeleton();
        Motion result = BvhReader.read(out).motion();
        Motion source = BvhReader.read(in).motion();
        for (int v = 1; v < target.vertexCount(); v++) {
            for (int k = 0; k < 3; k++) {
                assertEquals(target.offset(v, k), result.skeleton().offset(v, k), 1e-9, target.name(v));
            }
        }
        double ratio = org.retarget.pipeline.RootTranslation.hipHeight(target, 1)
                / org.retarget.pipeline.RootTranslation.hipHeight(source.skeleton(), 1);
        assertEquals(source.value(10, 1) * ratio, result.value(10, 1), 1e-6);

        // the same take converted for Daz: another rig (hip, abdomen, lThigh, ...), so its own hierarchy
        Path daz = data.resolve("variants/05_20_daz.bvh");
        Path onDaz = dir.resolve("on_daz.bvh");
        CommandRun across = CommandRun.of(data.resolve("05_20.bvh").toString(), "--method", "transfer",
                "--target-skeleton", daz.toString(), "-q", "-o", onDaz.toString());
        assertEquals(0, across.exitCode(), across.err());
        Skeleton dazRig = BvhReader.readSkeleton(daz);
        Skeleton written = BvhReader.read(onDaz).motion().skeleton();
        assertTrue(org.retarget.skeleton.Correspondence.sameTree(dazRig, written));
        assertArrayEquals(dazRig.offsets(), written.offsets(), 0.0);
    }
}

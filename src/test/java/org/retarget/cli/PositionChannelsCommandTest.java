package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.RootTranslation;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * {@code --position-channels auto|replace|add} on {@code inspect} and {@code retarget}, on the
 * hand-written {@code bvh/position_channels_near_zero.bvh} (Spine's channels about 0, LeftArm's repeating
 * its OFFSET) and on MakeHuman's T-pose.
 */
class PositionChannelsCommandTest {
    @TempDir
    Path dir;

    private Path fixture() throws IOException {
        Path p = dir.resolve("near_zero.bvh");
        try (InputStream in = PositionChannelsCommandTest.class.getResourceAsStream("/bvh/position_channels_near_zero.bvh")) {
            Files.write(p, in.readAllBytes());
        }
        return p;
    }

    @Test
    void inspectShowsTheReadingOfEachJoint() throws IOException {
        Path in = fixture();
        CommandRun auto = CommandRun.of("inspect", in.toString());
        assertEquals(0, auto.exitCode(), auto.err());
        assertTrue(auto.err().startsWith("retarget: warning: " + in + ":6: 1 joint below the root (Spine)"),
                auto.err());
        assertTrue(auto.err().endsWith("(replacing it would collapse those bones); --position-channels replace reads"
                + " them so\n"), auto.err());
        assertEquals(1, auto.err().lines().count(), "one line");
        assertTrue(auto.out().contains("Spine  0 10 0  |10|  Xposition Yposition Zposition Zrotation Xrotation"
                + " Yrotation (ZXY), positions added to the OFFSET\n"), auto.out());
        assertTrue(auto.out().contains("LeftArm  3 0 0  |3|  Xposition Yposition Zposition Zrotation Xrotation"
                + " Yrotation (ZXY)\n"), auto.out());
        CommandRun replace = CommandRun.of("inspect", "--position-channels", "replace", in.toString());
        assertEquals("", replace.err());
        assertFalse(replace.out().contains("added to the OFFSET"), replace.out());
        CommandRun add = CommandRun.of("inspect", "--position-channels", "ADD", in.toString());
        assertEquals("", add.err());
        assertTrue(add.out().contains("Yrotation (ZXY), positions added to the OFFSET\n        End Site LeftArm_End"),
                add.out());
        CommandRun bad = CommandRun.of("inspect", "--position-channels", "ignore", in.toString());
        assertEquals(2, bad.exitCode());
        assertTrue(bad.err().contains("expected auto, replace or add, was 'ignore'"), bad.err());
    }

    /**
     * A retarget writes the channels it added to the OFFSET less the edited OFFSET: the spine twice as
     * long has OFFSET 0 20 0 and its channels, the displacement of a bone twice as long, 0 and twice about
     * 4e-5. The angle transfer's output is the same file under each reading (the readings differ in the
     * figure, not in the values); read back, the head stands on the doubled spine.
     */
    @Test
    void retargetWritesTheChannelsInTheFilesReading() throws IOException {
        Path in = fixture();
        String written = null;
        for (String reading : new String[] {"auto", "replace", "add"}) {
            Path out = dir.resolve(reading + ".bvh");
            CommandRun run = CommandRun.of(in.toString(), "-o", out.toString(), "--method", "transfer", "--scale",
                    "Hips=2", "--position-channels", reading, "-q");
            assertEquals(0, run.exitCode(), run.err());
            assertEquals(reading.equals("auto"), run.err().contains("1 joint below the root (Spine) has position"
                    + " channels near 0"), "-q keeps warnings about the input: " + run.err());
            // the replace reading's file: the default reading would add the Spine's near-0 channels
            assertEquals(reading.equals("replace"), run.err().contains("retarget: warning: " + out + ": 1 joint below"
                    + " the root (Spine) has position channels written for the replace reading, as read; the default"
                    + " reading reads them otherwise: read it back with --position-channels replace\n"), run.err());
            String text = Files.readString(out);
            assertTrue(text.contains("\n\t\tOFFSET 0 20 0\n"), text);
            assertTrue(text.endsWith("\n0 1 0 0 0 0 0 0 0 0 0 0 0 0 0 3 0 0 0 0 0\n"
                    + "0.5 1 0 10 0 0 0.00008 0 -0.00004 0 0 0 20 0 0 3.1 0 0 0 30 0\n"), text);
            if (written != null) {
                assertEquals(written, text, reading);
            }
            written = text;
        }
        assertEquals(1 + 20 + 5, headHeight(BvhReader.read(dir.resolve("auto.bvh")).motion()), 1e-12);
    }

    /** The head's height in frame 1. */
    private static double headHeight(Motion m) {
        Skeleton s = m.skeleton();
        double[] x = new ForwardKinematics(s).compute(m.frame(0)).positions();
        return x[3 * s.indexOf("Head") + 1];
    }

    /**
     * dgp on MakeHuman's T-pose with longer arms: the output keeps its position channels at about 0 (so
     * MakeHuman reads it as it read the input), reads back with the same 143 joints added, and is a T-pose
     * with arms 1.2 times as long, not a collapsed figure.
     */
    @Test
    void theMakeHumanTPoseRetargetsAsATPose() throws IOException {
        Path in = SharedBvhData.file("other/makehuman/mh_tpose.bvh");
        Path out = dir.resolve("mh_arms.bvh");
        CommandRun run = CommandRun.of(in.toString(), "-o", out.toString(), "--scale", "arms=1.2", "-q");
        assertEquals(0, run.exitCode(), run.err());
        Motion source = BvhReader.read(in).motion();
        Motion result = BvhReader.read(out).motion();
        Skeleton s = result.skeleton();
        int added = 0;
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.positionsAddedToOffset(v)) {
                added++;
                for (int k = 0; k < 3; k++) {
                    double file = result.value(0, s.channelStart(v) + k) - s.offset(v, s.channel(v, k).axis());
                    assertTrue(Math.abs(file) < 1e-3, s.name(v) + " writes " + file);
                }
            }
        }
        assertEquals(143, added);
        int wrist = s.indexOf("wrist.L");
        double[] x = new ForwardKinematics(s).compute(result.frame(0)).positions();
        double[] y = new ForwardKinematics(source.skeleton()).compute(source.frame(0)).positions();
        double span = Math.abs(x[3 * wrist] - x[3 * s.indexOf("wrist.R")]);
        double sourceSpan = Math.abs(y[3 * wrist] - y[3 * s.indexOf("wrist.R")]);
        assertTrue(sourceSpan > 0.5 * source.skeleton().height(), "the source's wrists are a T-pose apart: " + sourceSpan);
        assertTrue(span > 1.1 * sourceSpan, "longer arms reach further: " + span + " against " + sourceSpan);
    }

    /**
     * The review's two cases end to end: MakeHuman's T-pose onto its skeleton with {@code upperleg01.R}'s
     * OFFSET 0.4 higher, and a still root above a translated {@code Hips} read as added, scaled with the
     * hip height. Read back by default, each output is the pose the angle transfer made (to the 6
     * places written); before, the right leg moved 1.14 (7 % of the height) and the hips 94 down.
     */
    @Test
    void outputsReadBackAsThePoseWritten() throws IOException {
        Path in = SharedBvhData.file("other/makehuman/mh_tpose.bvh");
        String text = Files.readString(in);
        String leg = "OFFSET -1.026150 0.083862 -0.083200";
        assertTrue(text.contains(leg));
        Path mod = dir.resolve("mod.bvh");
        Files.writeString(mod, text.replaceFirst(leg, "OFFSET -1.026150 0.483862 -0.083200"));
        Path out = dir.resolve("onto_mod.bvh");
        CommandRun run = CommandRun.of(in.toString(), "--target-skeleton", mod.toString(), "-o", out.toString(),
                "--method", "transfer", "-q");
        assertEquals(0, run.exitCode(), run.err());
        Motion source = BvhReader.read(in).motion();
        Motion expected = AngleTransfer.of(RootTranslation.COPY, 1).transfer(source,
                Morphology.identity(source.skeleton()).withOffsetsOf(BvhReader.readSkeleton(mod), "mod"));
        assertSamePose(expected, BvhReader.read(out).motion(), 1e-5);

        Path still = dir.resolve("still.bvh");
        try (InputStream s = PositionChannelsCommandTest.class.getResourceAsStream("/bvh/still_root_hips_near_zero.bvh")) {
            Files.write(still, s.readAllBytes());
        }
        Path scaled = dir.resolve("still_legs.bvh");
        run = CommandRun.of(still.toString(), "--scale", "legs=0.8", "--root-translation", "scale", "--method",
                "transfer", "-o", scaled.toString(), "-q");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.err().contains("retarget: warning: " + scaled + ": 1 joint below the root whose position"
                + " channels were read as added to the OFFSET (Hips) has them written as the translation,"
                + " replacing the OFFSET, as the output moves it off the OFFSET: read back by default as written,"
                + " but readers that add the channels to the OFFSET (MakeHuman, three.js) place it elsewhere\n"),
                run.err());
        Motion stillSource = BvhReader.read(still).motion();
        Morphology legs = Morphology.identity(stillSource.skeleton()).scaled(List.of(MorphologySpec.parse("legs=0.8")));
        assertSamePose(AngleTransfer.of(RootTranslation.SCALE, 1).transfer(stillSource, legs),
                BvhReader.read(scaled).motion(), 1e-5);
    }

    /** Every joint of every frame within {@code tolerance} of the height. */
    private static void assertSamePose(Motion expected, Motion actual, double tolerance) {
        Skeleton s = expected.skeleton();
        ForwardKinematics a = new ForwardKinematics(s);
        ForwardKinematics b = new ForwardKinematics(actual.skeleton());
        for (int t = 0; t < expected.frameCount(); t++) {
            double[] x = a.compute(expected.frame(t)).positions().clone();
            double[] y = b.compute(actual.frame(t)).positions();
            for (int i = 0; i < x.length; i++) {
                assertEquals(x[i], y[i], tolerance * s.height(), "frame " + t + ", " + s.name(i / 3));
            }
        }
    }

    /**
     * The warning's hint, {@code --position-channels replace}, holds on every command that reads a
     * motion (all but {@code map}, which reads skeletons, and {@code help}): each takes the option,
     * and the ones run here warn with the hint under the default and read without a warning under it.
     */
    @Test
    void everyCommandThatReadsAMotionTakesTheReading() throws IOException {
        List<String> without = new java.util.ArrayList<>();
        for (picocli.CommandLine sub : RetargetCommand.commandLine().getSubcommands().values()) {
            if (sub.getCommandSpec().findOption("--position-channels") == null) {
                without.add(sub.getCommandName());
            }
        }
        assertEquals(List.of("map", "help"), without);
        Path in = fixture();
        String hint = "; --position-channels replace reads them so\n";
        String[][] commands = {
            {"contacts", in.toString()},
            {"represent", in.toString(), "-o", dir.resolve("r.csv").toString()},
            {"view", in.toString(), "-o", dir.resolve("v.html").toString()},
            {"render", in.toString(), "--frame", "0", "-o", dir.resolve("r.png").toString()},
        };
        for (String[] command : commands) {
            CommandRun auto = CommandRun.of(command);
            assertEquals(0, auto.exitCode(), auto.err());
            assertTrue(auto.err().contains("(Spine)") && auto.err().contains(hint), command[0] + ": " + auto.err());
            String[] replacing = java.util.Arrays.copyOf(command, command.length + 2);
            replacing[command.length] = "--position-channels";
            replacing[command.length + 1] = "replace";
            CommandRun replace = CommandRun.of(replacing);
            assertEquals(0, replace.exitCode(), replace.err());
            assertFalse(replace.err().contains("warning"), command[0] + ": " + replace.err());
        }
    }
}

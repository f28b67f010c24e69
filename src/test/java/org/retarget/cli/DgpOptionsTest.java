package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.dgp.InterFrame;
import org.retarget.pipeline.AnchorWeight;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.StageChain;
import org.retarget.pipeline.WarmStart;
import org.retarget.solve.NonMonotoneRule;
import picocli.CommandLine;

class DgpOptionsTest {
    @TempDir
    Path dir;

    private Path small() throws IOException {
        return Fixtures.write(dir, "small.bvh", Fixtures.SMALL);
    }

    @Test
    void reportHoldsTheSummaryAndEveryFrame() throws IOException {
        Path out = dir.resolve("o.bvh");
        Path report = dir.resolve("r/run.json");
        CommandRun run = CommandRun.of(small().toString(), "--scale", "LeftShoulder=0.7", "--steps", "2",
                "--report", report.toString(), "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        JsonNode json = new ObjectMapper().readTree(report.toFile());
        JsonNode summary = json.get("summary");
        assertEquals(2, summary.get("frames").asInt());
        assertEquals(2, summary.get("stages").asInt());
        assertTrue(summary.get("evaluations").asLong() >= 4, summary.toString());
        assertTrue(summary.has("solveSeconds"));
        JsonNode frames = json.get("frames");
        assertEquals(2, frames.size());
        long evaluations = 0;
        long iterations = 0;
        for (JsonNode f : frames) {
            evaluations += f.get("evaluations").asLong();
            iterations += f.get("iterations").asLong();
            assertTrue(f.has("stress") && f.has("residual") && f.has("iterations") && f.has("stopReason"), f.toString());
        }
        assertEquals(summary.get("evaluations").asLong(), evaluations);
        // the clavicle changed: the solver moved (it does not start at the answer)
        assertEquals(summary.get("iterations").asLong(), iterations);
        assertTrue(iterations > 0, summary.toString());
        assertTrue(json.get("contacts").isArray());
        assertTrue(Files.exists(out));
    }

    @Test
    void quietPrintsNothing() throws IOException {
        CommandRun run = CommandRun.of(small().toString(), "-q", "-o", dir.resolve("o.bvh").toString());
        assertEquals(0, run.exitCode(), run.err());
        assertEquals("", run.err());
    }

    @Test
    void badValuesAreUsageErrorsWithTheValue() throws IOException {
        String in = small().toString();
        String out = dir.resolve("o.bvh").toString();
        CommandRun steps = CommandRun.of(in, "--steps", "0", "-o", out);
        assertEquals(2, steps.exitCode());
        assertEquals("retarget: --steps must be between 1 and 100, was 0\n", steps.err());
        CommandRun form = CommandRun.of(in, "--inter-frame", "sphere", "-o", out);
        assertEquals(2, form.exitCode());
        assertEquals("retarget: Invalid value for option '--inter-frame': expected position, distance or"
                + " distance-unscaled, was 'sphere'\n", form.err());
        CommandRun tol = CommandRun.of(in, "--tolerance", "-1", "-o", out);
        assertEquals("retarget: --tolerance must be a number >= 0, was -1.0\n", tol.err());
        CommandRun rule = CommandRun.of(in, "--nonmonotone", "armijo", "-o", out);
        assertEquals("retarget: Invalid value for option '--nonmonotone': expected gll or zh, was 'armijo'\n",
                rule.err());
        assertFalse(Files.exists(dir.resolve("o.bvh")));
    }

    @Test
    void overflowingValuesAreUsageErrorsWithTheAllowedRange() throws IOException {
        String in = small().toString();
        String out = dir.resolve("o.bvh").toString();
        assertEquals(new CommandRun(2, "", "retarget: --scale: the factor in \"all=1e308\" must be a number from 1e-6"
                + " to 1e6, was \"1e308\"\n"), CommandRun.of(in, "--method", "transfer", "--scale", "all=1e308", "-o", out));
        assertEquals(2, CommandRun.of(in, "--scale", "all=1e300", "-o", out).exitCode());
        assertEquals(new CommandRun(2, "", "retarget: --anchor-weight must be a number from 1e-6 to 1e6, Nx (N times"
                + " the balanced weight, N in that range, e.g. 3.5x) or 'balanced', was '1e308'\n"),
                CommandRun.of(in, "--scale", "all=2", "--anchor-weight", "1e308", "-o", out));
        assertEquals(2, CommandRun.of(in, "--scale", "all=2", "--anchor-weight", "1e308x", "-o", out).exitCode());
        assertEquals(new CommandRun(2, "", "retarget: --foot-weight must be a number from 0 to 1e6, was 1e308\n"),
                CommandRun.of(in, "--scale", "all=2", "--foot-weight", "1e308", "-o", out));
        assertEquals(new CommandRun(2, "", "retarget: --memory must be between 1 and 1000, was 100000000\n"),
                CommandRun.of(in, "--scale", "all=2", "--memory", "100000000", "-o", out));
        assertEquals(new CommandRun(2, "", "retarget: --steps must be between 1 and 100, was 1000000\n"),
                CommandRun.of(in, "--scale", "all=2", "--steps", "1000000", "-o", out));
        assertFalse(Files.exists(dir.resolve("o.bvh")));
    }

    @Test
    void optionsThatDoNothingAreRefusedOrWarned() throws IOException {
        String in = small().toString();
        String out = dir.resolve("o.bvh").toString();
        assertEquals(new CommandRun(2, "", "retarget: --steps, --report are for --method dgp; --method transfer does"
                + " not use them\n"), CommandRun.of(in, "--method", "transfer", "--steps", "5", "--report",
                dir.resolve("x.json").toString(), "-o", out, "--scale", "all=2"));
        assertEquals(2, CommandRun.of(in, "--method", "transfer", "--keep-feet", "-d", dir.resolve("d").toString())
                .exitCode());
        CommandRun copy = CommandRun.of(in, "--method", "transfer", "-o", out);
        assertEquals(0, copy.exitCode(), copy.err());
        assertTrue(copy.err().startsWith("retarget: warning: no --scale or --target-skeleton: the output is the"
                + " input's motion on its own skeleton (a rewritten copy)\n"), copy.err());
    }

    @Test
    void optionsReachTheSettings() {
        RetargetCommand command = new RetargetCommand();
        new CommandLine(command).parseArgs("in.bvh", "-o", "x.bvh", "--inter-frame", "distance-unscaled",
                "--warm-start", "plain", "--nonmonotone", "zh", "--tolerance", "1e-4", "--max-iterations", "50",
                "--max-evaluations", "70", "--delta", "3", "--fresh-spectral-step", "--steps", "5", "--memory", "5", "--transfer-check", "--interaction-horizon", "0.25");
        var s = command.dgpOptions.settings();
        assertEquals(InterFrame.DISTANCE_UNSCALED, s.interFrame());
        assertEquals(WarmStart.PLAIN, s.warmStart());
        assertEquals(NonMonotoneRule.ZHANG_HAGER, s.spg().rule());
        assertEquals(1e-4, s.spg().stepDecreaseTolerance());
        assertEquals(50, s.spg().maxIterations());
        assertEquals(70, s.spg().maxEvaluations());
        assertEquals(5, s.spg().memory());
        assertEquals(3, s.delta(100));
        assertFalse(s.carrySpectralStep());
        assertEquals(5, s.steps());
        assertTrue(s.transferCheck());
        assertEquals(0.25, s.interactionHorizonSeconds());
        // seconds of the clip: 30 frames at 120 frames a second, 7.5 at 30; no frame time, unbounded
        assertEquals(30, s.interactionHorizonFrames(1 / 120.0), 1e-12);
        assertEquals(7.5, s.interactionHorizonFrames(1 / 30.0), 1e-12);
        assertEquals(Double.POSITIVE_INFINITY, s.interactionHorizonFrames(0));
        // a horizon that underflows in frames stays a horizon (the instance refuses 0 frames)
        assertTrue(s.withInteractionHorizon(Double.MIN_VALUE).interactionHorizonFrames(4) > 0);
        assertEquals(1, DgpSettings.defaults().interactionHorizonSeconds());
        RetargetCommand defaults = new RetargetCommand();
        new CommandLine(defaults).parseArgs("in.bvh", "-o", "x.bvh");
        assertFalse(defaults.dgpOptions.settings().transferCheck());
        assertEquals(WarmStart.EXTRAPOLATED, defaults.dgpOptions.settings().warmStart());
        assertEquals(StageChain.GUIDED, defaults.dgpOptions.settings().stageChain());
        assertTrue(defaults.dgpOptions.settings().precondition());
        RetargetCommand chained = new RetargetCommand();
        new CommandLine(chained).parseArgs("in.bvh", "-o", "x.bvh", "--chained-steps", "--no-precondition");
        assertFalse(chained.dgpOptions.settings().precondition());
        assertEquals(StageChain.CHAINED, chained.dgpOptions.settings().stageChain());
    }

    @Test
    void paperSelectsTheLiteralChoicesAndKeepsTheRest() {
        DgpOptions o = new DgpOptions();
        new CommandLine(o).parseArgs("--paper", "--steps", "5", "--tolerance", "1e-3");
        DgpSettings s = o.settings();
        assertEquals(InterFrame.DISTANCE_UNSCALED, s.interFrame());
        assertEquals(WarmStart.PLAIN, s.warmStart());
        assertFalse(s.carrySpectralStep());
        assertEquals(AnchorWeight.of(1), s.anchorWeight());
        assertEquals(OptionalDouble.of(0), s.footWeight());
        assertEquals(0.0, s.smoothingFrames());
        assertFalse(s.transferCheck());
        assertEquals(5, s.steps());
        assertEquals(1e-3, s.spg().stepDecreaseTolerance());
        assertFalse(s.precondition());
        assertEquals(StageChain.CHAINED, s.stageChain());
        assertEquals(0.0, s.postureWeight(), "the paper's instance has no posture terms");
        assertFalse(s.editReach(), "the paper's instance moves every joint");
        assertEquals(0.0, s.contactWeight(), "the paper's instance has no contact weights");
        assertFalse(s.clipFloor());
        assertEquals(Double.POSITIVE_INFINITY, s.interactionHorizonFrames(1 / 120.0), "the paper's closest approach is unbounded");
        assertEquals(DgpSettings.defaults().paperLiteral().withSteps(5).withSpg(s.spg()), s,
                "nothing but the given options departs from the paper's choices");
    }

    @Test
    void anOptionGivenWithPaperChangesThatOneChoice() {
        DgpSettings paper = parsed("--paper");
        assertEquals(paper.withSmoothingFrames(2), parsed("--paper", "--smooth", "2"));
        assertEquals(paper.withEditReach(true), parsed("--paper", "--edit-reach"));
        assertEquals(paper.withPrecondition(true), parsed("--paper", "--precondition"));
        assertEquals(paper.withInterFrame(InterFrame.POSITION), parsed("--paper", "--inter-frame", "position"));
        assertEquals(paper.withWarmStart(WarmStart.EXTRAPOLATED), parsed("--paper", "--warm-start", "extrapolated"));
        assertEquals(paper.withAnchorWeight(AnchorWeight.balanced(3.5)), parsed("--paper", "--anchor-weight", "3.5x"));
        assertEquals(paper.withStageChain(StageChain.GUIDED), parsed("--paper", "--no-chained-steps"));
        assertEquals(paper.withTransferCheck(true), parsed("--paper", "--transfer-check"));
        assertEquals(paper.withContactWeight(100), parsed("--paper", "--contact-weight", "100"));
        assertEquals(paper.withFootWeightOfTheInterFrameTerms(), parsed("--paper", "--keep-feet"));
        assertEquals(paper.withFootWeight(3), parsed("--paper", "--foot-weight", "3"));
        assertEquals(paper.withCarrySpectralStep(true), parsed("--paper", "--no-fresh-spectral-step"));
        assertEquals(paper.withClipFloor(true), parsed("--paper", "--clip-floor"));
        assertEquals(paper.withTwistToTransfer(true), parsed("--paper", "--transfer-twist"));
        assertEquals(paper.withInteractionHorizon(0.5), parsed("--paper", "--interaction-horizon", "0.5"));
    }

    @Test
    void anOptionGivenWithPaperWorksMixedIntoTheCommand() {
        RetargetCommand c = new RetargetCommand();
        new CommandLine(c).parseArgs("in.bvh", "-o", "x.bvh", "--paper", "--smooth", "2", "--no-chained-steps");
        assertEquals(DgpSettings.defaults().paperLiteral().withSmoothingFrames(2).withStageChain(StageChain.GUIDED),
                c.dgpOptions.settings());
        RetargetCommand plain = new RetargetCommand();
        new CommandLine(plain).parseArgs("in.bvh", "-o", "x.bvh", "--paper");
        assertEquals(DgpSettings.defaults().paperLiteral(), plain.dgpOptions.settings());
    }

    private static DgpSettings parsed(String... args) {
        DgpOptions o = new DgpOptions();
        new CommandLine(o).parseArgs(args);
        return o.settings();
    }

    @Test
    void contactWeightOption() {
        DgpOptions o = new DgpOptions();
        new CommandLine(o).parseArgs();
        assertEquals(DgpSettings.DEFAULT_CONTACT_WEIGHT, o.settings().contactWeight());
        DgpOptions off = new DgpOptions();
        new CommandLine(off).parseArgs("--contact-weight", "0");
        assertEquals(0.0, off.settings().contactWeight());
        DgpOptions negative = new DgpOptions();
        new CommandLine(negative).parseArgs("--contact-weight", "-1");
        assertThrows(RuntimeException.class, negative::settings);
    }

    @Test
    void editReachOption() {
        DgpOptions o = new DgpOptions();
        new CommandLine(o).parseArgs();
        assertTrue(o.settings().editReach());
        DgpOptions off = new DgpOptions();
        new CommandLine(off).parseArgs("--no-edit-reach");
        assertFalse(off.settings().editReach());
        assertFalse(parsed("--paper").editReach());
    }

    @Test
    void clipFloorOption() {
        assertTrue(parsed().clipFloor());
        assertFalse(parsed("--no-clip-floor").clipFloor());
        assertEquals(DgpSettings.defaults().withClipFloor(false), parsed("--no-clip-floor"),
                "--no-clip-floor changes nothing else");
        assertTrue(parsed().twistToTransfer());
        assertEquals(DgpSettings.defaults().withTwistToTransfer(false), parsed("--no-transfer-twist"),
                "--no-transfer-twist changes nothing else");
    }

    @Test
    void postureWeightOption() {
        DgpOptions o = new DgpOptions();
        new CommandLine(o).parseArgs();
        assertEquals(DgpSettings.DEFAULT_POSTURE_WEIGHT, o.settings().postureWeight());
        DgpOptions off = new DgpOptions();
        new CommandLine(off).parseArgs("--posture-weight", "0");
        assertEquals(0.0, off.settings().postureWeight());
        DgpOptions negative = new DgpOptions();
        new CommandLine(negative).parseArgs("--posture-weight", "-1");
        assertThrows(RuntimeException.class, negative::settings);
    }

    @Test
    void anchorWeightSmoothingAndFeetOptions() {
        DgpOptions o = new DgpOptions();
        new CommandLine(o).parseArgs();
        // the option's default text and the settings' default are the same weight
        assertEquals(DgpSettings.DEFAULT_ANCHOR_WEIGHT, o.settings().anchorWeight());
        assertEquals(AnchorWeight.balanced(3.5), o.settings().anchorWeight());
        assertEquals(OptionalDouble.empty(), o.settings().footWeight(), "feet follow the inter-frame weight");
        assertEquals(41.0, o.settings().footWeight(41.0));
        assertEquals(DgpSettings.DEFAULT_SMOOTHING_FRAMES, o.settings().smoothingFrames());
        o = new DgpOptions();
        new CommandLine(o).parseArgs("--anchor-weight", "balanced", "--foot-weight", "3", "--smooth", "0");
        assertEquals(AnchorWeight.balanced(1), o.settings().anchorWeight());
        assertEquals(OptionalDouble.of(3), o.settings().footWeight());
        assertEquals(0.0, o.settings().smoothingFrames());
        o = new DgpOptions();
        new CommandLine(o).parseArgs("--anchor-weight", "40", "--no-keep-feet", "--foot-weight", "3");
        assertEquals(AnchorWeight.of(40), o.settings().anchorWeight());
        assertEquals(OptionalDouble.of(0), o.settings().footWeight());
        o = new DgpOptions();
        new CommandLine(o).parseArgs("--anchor-weight", "2.5X");
        assertEquals(AnchorWeight.balanced(2.5), o.settings().anchorWeight());
        for (String bad : new String[] {"0", "-2", "heavy", "Infinity", "x", "0x", "-1x"}) {
            DgpOptions b = new DgpOptions();
            new CommandLine(b).parseArgs("--anchor-weight", bad);
            UserError e = assertThrows(UserError.class, b::settings);
            assertEquals(ExitCode.USAGE, e.exitCode(), bad);
        }
        for (String[] bad : new String[][] {{"--foot-weight", "-1"}, {"--smooth", "-1"}, {"--smooth", "Infinity"}}) {
            DgpOptions b = new DgpOptions();
            new CommandLine(b).parseArgs(bad);
            assertEquals(ExitCode.USAGE, assertThrows(UserError.class, b::settings).exitCode(), bad[0]);
        }
    }
}

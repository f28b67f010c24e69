package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.retarget.analysis.ContactOptions;
import org.retarget.analysis.plot.ViewerPage;
import org.retarget.pipeline.PlantedFeet;
import org.retarget.skeleton.Motion;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget view A.bvh [B.bvh ...] -o view.html}: an interactive viewer in one HTML file. */
@Command(name = "view", header = "Writes one HTML page that plays motions side by side in 3D, contacts in red (offline).",
        mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false, usageHelpWidth = 100,
        description = {"Writes one self-contained HTML page (three.js and the clips inside; it opens from disk in"
            + " any current browser, no server, no network) that plays the motions side by side, or overlaid,"
            + " under one orbit camera: play/pause, a frame slider, playback speed, the arrow keys step one frame."
            + " Contacts of the FIRST motion are drawn in red in every panel, as 'render' draws them (solid where"
            + " the panel keeps the contact, dashed where it is lost); each clip's planted feet are marked on the"
            + " floor. Any rigs (other-rig panels are drawn at the first's size).",
            "Frames are the first motion's: a clip at another frame rate shows its frame nearest the same time.",
            "Open it with ?frame=N to start at frame N; ?check=N writes every clip's joint positions at frame N"
                + " as JSON into <pre id=\"positions\"> (docs/viewer.md).", ""},
        footerHeading = "%nExamples:%n",
        footer = {"  retarget view walk.bvh walk_transfer.bvh walk_dgp.bvh -o walk.html \\",
            "      --labels original,transfer,retargeted",
            "  retarget view walk.bvh walk_on_character.bvh --overlay -o compare.html"})
public final class ViewCommand implements Callable<Integer> {

    @Parameters(paramLabel = "IN.bvh", arity = "1..*",
            description = "The motions, first the one whose contacts are shown, e.g. original.bvh retargeted.bvh.")
    List<Path> inputs = new ArrayList<>();

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.html", required = true,
            description = "The page to write (parent folders are created; written to a temporary file, then moved"
                + " into place). e.g. -o out/walk.html")
    Path output;

    @Option(names = "--overlay", description = "All motions in one panel, each in its colour, instead of side by side.")
    boolean overlay;

    @Mixin
    PanelOptions panelOptions;

    @Mixin
    PositionChannelsOption positionChannels;

    @Mixin
    VerboseOption verbose;

    @Mixin
    QuietOption quietOption;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        ContactOptions contacts = panelOptions.contacts();
        int upAxis = panelOptions.upAxis;
        panelOptions.checkLabels(inputs);
        Outputs.checkOutput("-o", output, inputs);
        PrintWriter err = spec.commandLine().getErr();
        List<ViewerPage.Clip> clips = new ArrayList<>();
        for (int i = 0; i < inputs.size(); i++) {
            Path p = inputs.get(i);
            Motion m = Inputs.read(p, positionChannels.reading, err).motion();
            if (m.frameCount() == 0) {
                throw new UserError(ExitCode.BAD_INPUT, p + ": has no frames to show");
            }
            String name = p.getFileName() != null ? p.getFileName().toString() : p.toString();
            clips.add(new ViewerPage.Clip(name, panelOptions.label(i, p), m, feet(m, upAxis)));
        }
        Motion first = clips.get(0).motion();
        for (int i = 1; i < clips.size(); i++) {
            Motion m = clips.get(i).motion();
            if (m.frameTimeSeconds() != first.frameTimeSeconds()) {
                err.println("retarget: warning: " + inputs.get(i) + " is at " + rate(m) + " frames/s, " + inputs.get(0)
                        + " at " + rate(first) + ": the page shows its frame nearest the first's time");
                err.flush();
            }
        }
        ViewerPage.write(clips, new ViewerPage.Options(overlay, upAxis, contacts), output);
        report(err, "wrote %s (%d %s, %d frames, %.1f MB)", output, clips.size(), clips.size() == 1 ? "clip" : "clips",
                first.frameCount(), Files.size(output) / 1e6);
        return ExitCode.OK.code();
    }

    /** The clip's planted feet ({@link PlantedFeet}) as the page marks them. */
    static ViewerPage.Feet feet(Motion m, int up) {
        PlantedFeet planted = PlantedFeet.of(m, up);
        int k = planted.count();
        double[] weights = new double[m.frameCount() * k];
        for (int t = 0; t < m.frameCount(); t++) {
            for (int i = 0; i < k; i++) {
                weights[t * k + i] = planted.weight(t, i);
            }
        }
        return new ViewerPage.Feet(planted.vertices(), weights);
    }

    private void report(PrintWriter err, String format, Object... args) {
        if (!quietOption.quiet) {
            err.println("retarget: " + String.format(Locale.ROOT, format, args));
            err.flush();
        }
    }

    private static String rate(Motion m) {
        return String.format(Locale.ROOT, "%.4g", 1 / m.frameTimeSeconds());
    }
}

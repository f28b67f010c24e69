package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.retarget.analysis.ContactOptions;
import org.retarget.analysis.ContactSpan;
import org.retarget.analysis.Contacts;
import org.retarget.analysis.plot.AnimatedGif;
import org.retarget.analysis.plot.Camera;
import org.retarget.analysis.plot.StickFigureRenderer;
import org.retarget.bvh.BvhFile;
import org.retarget.skeleton.Motion;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget render A.bvh [B.bvh ...]}: stick-figure pictures and animated previews. */
@Command(name = "render", header = "Draws motions of one clip side by side as stick figures, contacts in red (PNG, GIF).", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false, usageHelpWidth = 100,
        description = {"Draws motions of the same clip side by side as stick figures: bones as lines, joints as"
            + " dots, End Sites as open circles, one panel per file with its label, one shared scale and a ground"
            + " line. Contacts detected in the FIRST motion are drawn in red in every panel: solid where that"
            + " panel keeps the contact, dashed where it is lost, with the pair's distance in the panel's footer.",
            "View convention: y up (or --up-axis z), the character facing +z as in CMU files; 'front' looks at its"
                + " face. Frames are counted from 0.", ""},
        footerHeading = "%nExamples:%n",
        footer = {"  retarget render walk.bvh walk_transfer.bvh walk_dgp.bvh --time 1.5 \\",
            "      --labels original,transfer,retargeted -o walk.png",
            "  retarget render walk.bvh walk_dgp.bvh --gif walk.gif --from 0 --to 4s --fps 25",
            "  retarget render walk.bvh walk_dgp.bvh --key-frames -o keys/walk.png   (keys/walk_f0132.png, ...)"})
public final class RenderCommand implements Callable<Integer> {

    @Parameters(paramLabel = "IN.bvh", arity = "1..*",
            description = "The motions, first the one whose contacts are shown, e.g. original.bvh retargeted.bvh.")
    List<Path> inputs = new ArrayList<>();

    @Option(names = "--frame", paramLabel = "N", description = "The frame to draw (from 0), e.g. --frame 240.")
    Integer frame;

    @Option(names = "--time", paramLabel = "S", description = "The time to draw, in seconds (nearest frame), e.g. --time 2.5.")
    Double time;

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.png",
            description = "The PNG to write; with --key-frames the base name: OUT_f0132.png, ... e.g. -o pose.png")
    Path output;

    @Option(names = "--view", paramLabel = "VIEW", defaultValue = "front",
            description = "front, side (from the character's left), back, top, or an azimuth in degrees about the up axis"
                + " (0 = front, 90 = side). Default: ${DEFAULT-VALUE}. e.g. --view 30")
    String view;

    @Option(names = "--gif", paramLabel = "OUT.gif", description = "Also (or only) write an animated preview, looping forever. e.g. --gif out/walk.gif")
    Path gif;

    @Option(names = "--from", paramLabel = "A", defaultValue = "0",
            description = "First frame of the GIF: a frame number, or seconds with an s (e.g. 1.5s). Default: 0.")
    String from;

    @Option(names = "--to", paramLabel = "B",
            description = "Last frame of the GIF, as --from (default: the last frame). e.g. --to 4s")
    String to;

    @Option(names = "--fps", paramLabel = "F", defaultValue = "25",
            description = "Frames per second of the GIF (frames are sampled from the motion). Default: ${DEFAULT-VALUE}. e.g. --fps 12")
    double fps;

    @Option(names = "--key-frames",
            description = "Draw the frames where the first motion's contacts are closest, one PNG each (needs -o).")
    boolean keyFrames;

    @Option(names = "--size", paramLabel = "WxH", defaultValue = "380x520",
            description = "Size of one panel in pixels. Default: ${DEFAULT-VALUE}. e.g. --size 300x430")
    String size;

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
        if (output == null && gif == null) {
            throw new UserError(ExitCode.USAGE, "nothing to write: give -o OUT.png (with --frame, --time or --key-frames)"
                    + " and/or --gif OUT.gif");
        }
        if (frame != null && time != null) {
            throw new UserError(ExitCode.USAGE, "--frame and --time both given; choose one");
        }
        if (output != null && !keyFrames && frame == null && time == null) {
            throw new UserError(ExitCode.USAGE, "-o " + output + " needs --frame N, --time S or --key-frames");
        }
        if (keyFrames && (frame != null || time != null)) {
            throw new UserError(ExitCode.USAGE, "--key-frames picks the frames itself; drop --frame/--time");
        }
        if (keyFrames && output == null) {
            throw new UserError(ExitCode.USAGE, "--key-frames needs -o OUT.png as the base name");
        }
        if (time != null && !(time >= 0 && Double.isFinite(time))) {
            throw new UserError(ExitCode.USAGE, "--time must be a number of seconds >= 0, was " + time);
        }
        Arguments.positive("--fps", fps);
        ContactOptions options = panelOptions.contacts();
        Camera camera;
        try {
            camera = Camera.parse(view, panelOptions.upAxis);
        } catch (IllegalArgumentException e) {
            throw new UserError(ExitCode.USAGE, "--view: " + e.getMessage());
        }
        if (output != null && output.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".gif")) {
            throw new UserError(ExitCode.USAGE, "-o " + output + " writes PNG pictures; for an animation use --gif "
                    + output);
        }
        if (gif != null && gif.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")) {
            throw new UserError(ExitCode.USAGE, "--gif " + gif + " writes a GIF animation; for a picture use -o " + gif
                    + " --frame N");
        }
        if (output != null) {
            Outputs.checkOutput("-o", output, inputs);
        }
        if (gif != null) {
            Outputs.checkOutput("--gif", gif, inputs);
        }
        int[] panelSize = parseSize(size);
        List<StickFigureRenderer.Panel> panels = new ArrayList<>();
        panelOptions.checkLabels(inputs);
        int lastCommon = Integer.MAX_VALUE;
        for (int i = 0; i < inputs.size(); i++) {
            Path p = inputs.get(i);
            BvhFile file = Inputs.read(p, positionChannels.reading, spec.commandLine().getErr());
            Motion m = file.motion();
            if (m.frameCount() == 0) {
                throw new UserError(ExitCode.BAD_INPUT, p + ": has no frames to draw");
            }
            lastCommon = Math.min(lastCommon, m.frameCount() - 1);
            panels.add(new StickFigureRenderer.Panel(panelOptions.label(i, p), m));
        }
        Motion first = panels.get(0).motion();
        double frameTime = first.frameTimeSeconds();
        PrintWriter err = spec.commandLine().getErr();

        int single = -1;
        if (frame != null || time != null) {
            single = frame != null ? frame : (int) Math.round(time / frameTime);
            String asked = frame != null ? "--frame " + frame : "--time " + time;
            checkFrame(asked, single, lastCommon);
        }
        int gifFrom = 0;
        int gifTo = lastCommon;
        if (gif != null) {
            gifFrom = frameArgument("--from", from, frameTime);
            gifTo = to == null ? lastCommon : frameArgument("--to", to, frameTime);
            checkFrame("--from " + from, gifFrom, lastCommon);
            checkFrame("--to " + to, gifTo, lastCommon);
            if (gifTo < gifFrom) {
                throw new UserError(ExitCode.USAGE, "--to " + to + " is before --from " + from);
            }
        }
        List<ContactSpan> contacts = Contacts.detect(first, options);
        if (single >= 0) {
            StickFigureRenderer renderer = StickFigureRenderer.of(panels, camera, panelSize[0], panelSize[1], contacts, options,
                    single, single);
            renderer.writePng(single, output);
            report(err, "wrote %s (frame %d, %d x %d)", output, single, renderer.width(), renderer.height());
        }
        if (keyFrames) {
            int[] frames = Contacts.keyFrames(Contacts.episodes(contacts, first.skeleton()));
            if (frames.length == 0) {
                report(err, "no contacts within %s x height in %s: no key frames", number(panelOptions.contactThreshold),
                        inputs.get(0));
            }
            for (int t : frames) {
                if (t > lastCommon) {
                    continue;
                }
                StickFigureRenderer renderer = StickFigureRenderer.of(panels, camera, panelSize[0], panelSize[1], contacts,
                        options, t, t);
                Path out = keyFramePath(output, t);
                Outputs.checkOutput("--key-frames", out, inputs);
                renderer.writePng(t, out);
                report(err, "wrote %s (key frame %d, %.3f s)", out, t, t * frameTime);
            }
        }
        if (gif != null) {
            double sourceFps = frameTime > 0 ? 1 / frameTime : fps;
            int step = Math.max(1, (int) Math.round(sourceFps / fps));
            int delay = AnimatedGif.delayForFps(sourceFps / step);
            StickFigureRenderer renderer = StickFigureRenderer.of(panels, camera, panelSize[0], panelSize[1], contacts, options,
                    gifFrom, gifTo);
            int count = renderer.writeGif(gif, gifFrom, gifTo, step, delay);
            report(err, "wrote %s (%d frames, every %d of the motion's, %d/100 s each)", gif, count, step, delay);
        }
        return ExitCode.OK.code();
    }

    private void report(PrintWriter err, String format, Object... args) {
        if (!quietOption.quiet) {
            err.println("retarget: " + String.format(Locale.ROOT, format, args));
            err.flush();
        }
    }

    /** {@code dir/name.png} → {@code dir/name_f0132.png}. */
    static Path keyFramePath(Path output, int frame) {
        String name = output.getFileName().toString();
        int dot = name.lastIndexOf('.');
        String stem = dot > 0 ? name.substring(0, dot) : name;
        String ext = dot > 0 ? name.substring(dot) : ".png";
        return output.resolveSibling(String.format(Locale.ROOT, "%s_f%04d%s", stem, frame, ext));
    }

    private static void checkFrame(String asked, int t, int last) {
        if (t < 0 || t > last) {
            throw new UserError(ExitCode.USAGE, asked + " is frame " + t + ", outside the frames 0.." + last
                    + " that every input has");
        }
    }

    /** A frame number, or seconds when the value ends with {@code s}. */
    static int frameArgument(String option, String value, double frameTime) {
        String v = value.trim().toLowerCase(Locale.ROOT);
        try {
            if (v.endsWith("s")) {
                return (int) Math.round(Double.parseDouble(v.substring(0, v.length() - 1)) / frameTime);
            }
            return Integer.parseInt(v);
        } catch (NumberFormatException e) {
            throw new UserError(ExitCode.USAGE, option + " must be a frame number or seconds like 1.5s, was \""
                    + value + "\"");
        }
    }

    static int[] parseSize(String text) {
        String[] parts = text.toLowerCase(Locale.ROOT).split("x");
        try {
            if (parts.length == 2) {
                int w = Integer.parseInt(parts[0].trim());
                int h = Integer.parseInt(parts[1].trim());
                if (w >= 120 && h >= 160 && w <= 4000 && h <= 4000) {
                    return new int[] {w, h};
                }
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new UserError(ExitCode.USAGE, "--size must be WIDTHxHEIGHT, 120x160 to 4000x4000 pixels, was \""
                + text + "\"");
    }

    private static String number(double d) {
        return String.format(Locale.ROOT, "%s", d);
    }
}

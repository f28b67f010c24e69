package org.retarget.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.retarget.bvh.BvhFile;
import org.retarget.pipeline.RootTranslation;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.BoneGroups;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code retarget inspect IN.bvh}: what a file holds, and what the morphology edits resolve to. */
@Command(name = "inspect", header = "Prints a file's joint tree, frames, height and what each bone group resolves to.", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        usageHelpWidth = 100,
        description = "Prints the joint tree (offsets, bone lengths, channel orders), frames, frame time, fps,"
            + " height, and the bones each named bone group resolves to on this skeleton.",
        footerHeading = "%nExample:%n",
        footer = {"  retarget inspect walk.bvh"})
public final class InspectCommand implements Callable<Integer> {

    @Parameters(paramLabel = "IN.bvh", description = "The file to describe, e.g. walk.bvh.")
    Path input;

    @CommandLine.Option(names = "--up-axis", paramLabel = "AXIS", defaultValue = "y",
            converter = RetargetCommand.AxisConverter.class,
            description = "The vertical axis for the hip height: x, y or z (default: y). e.g. --up-axis z")
    int upAxis;

    @CommandLine.Mixin
    PositionChannelsOption positionChannels;

    @CommandLine.Mixin
    VerboseOption verbose;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        BvhFile file = Inputs.read(input, positionChannels.reading, spec.commandLine().getErr());
        PrintWriter out = spec.commandLine().getOut();
        Motion motion = file.motion();
        Skeleton s = motion.skeleton();
        int translated = RootTranslation.translatedJoint(motion);
        int joints = s.jointNames().size();
        double ft = motion.frameTimeSeconds();
        out.printf(Locale.ROOT, "file        %s%n", input);
        out.printf(Locale.ROOT, "frames      %d%n", motion.frameCount());
        out.printf(Locale.ROOT, "frame time  %s s (%s fps), duration %s s%n", Double.toString(ft),
                ft > 0 ? number(1 / ft) : "-", number(ft * motion.frameCount()));
        out.printf(Locale.ROOT, "vertices    %d joints, %d End Sites, %d channels per frame%n", joints,
                s.vertexCount() - joints, s.channelCount());
        out.printf(Locale.ROOT, "height      %s (largest extent of the rest pose)%n", number(s.height()));
        boolean rootTranslated = s.parent(translated) < 0;
        out.printf(Locale.ROOT, "hip height  %s (%s above the lowest point of %s along %s)%n",
                number(RootTranslation.hipHeight(s, upAxis, translated)), s.name(translated)
                        + (rootTranslated ? "" : ", which carries the translation,"),
                rootTranslated ? "the rest pose" : "its subtree in the rest pose", "xyz".charAt(upAxis));
        double inPoses = RootTranslation.hipHeightInPoses(motion, upAxis, translated);
        out.printf(Locale.ROOT, "            %s%n", Double.isNaN(inPoses)
                ? "- in the clip's poses (no sampled frame stands on feet along " + "xyz".charAt(upAxis) + ")"
                : number(inPoses) + " in the clip's poses (median of the sampled frames where it stands, as"
                        + " --root-translation scale measures)");
        out.println();
        out.println("joint tree: NAME  OFFSET x y z  |bone| (length of OFFSET)  CHANNELS (rotation order)");
        for (int v = 0; v < s.vertexCount(); v++) {
            out.println(treeLine(s, v));
        }
        out.println();
        printBoneGroups(out, s, RootTranslation.unscalableBone(s, translated));
        printLandmarks(out, s);
        RepresentCommand.printDegreesOfFreedom(out, s);
        out.flush();
        return ExitCode.OK.code();
    }

    /** The body landmarks a retarget onto or from another rig matches (see {@code retarget map}). */
    static void printLandmarks(PrintWriter out, Skeleton s) {
        out.println("body landmarks (matched across rigs by --target-skeleton; 'retarget map' shows the pairs):");
        StringBuilder line = new StringBuilder();
        for (var e : BodyMap.of(s).landmarks().entrySet()) {
            String item = e.getKey() + " " + (e.getValue() < 0 ? "-" : s.name(e.getValue()));
            if (line.length() > 0 && line.length() + item.length() > 96) {
                out.println("  " + line);
                line.setLength(0);
            }
            line.append(line.length() > 0 ? ", " : "").append(item);
        }
        out.println("  " + line);
        out.println();
    }

    /**
     * One line per group: its bones as {@code Parent→Child}, or that it does not resolve here; the
     * bone {@code unscalable} ({@link RootTranslation#unscalableBone}, −1 for none) is left out of
     * every group, with a line saying why.
     */
    static void printBoneGroups(PrintWriter out, Skeleton s, int unscalable) {
        BoneGroups groups = BoneGroups.of(s);
        out.println("bone groups (for --scale GROUP=FACTOR; a bone Parent→Joint is the OFFSET of Joint):");
        int width = 0;
        for (String g : BoneGroups.GROUP_NAMES) {
            width = Math.max(width, g.length());
        }
        String still = unscalable >= 0 ? groups.describe(unscalable) : null;
        for (String g : BoneGroups.GROUP_NAMES) {
            List<Integer> bones = groups.bones(g).stream().filter(b -> b != unscalable).toList();
            String list;
            if (bones.isEmpty()) {
                list = groups.bones(g).isEmpty() ? "(does not resolve on this skeleton)" : "(only " + still + ", below)";
            } else if (g.equals("all")) {
                list = bones.size() + " bones: every OFFSET but the root's" + (still != null ? " and " + still : "");
            } else {
                List<String> names = new ArrayList<>();
                for (int b : bones) {
                    names.add(groups.describe(b));
                }
                list = String.join(", ", names);
            }
            out.printf(Locale.ROOT, "  %-" + width + "s  %s%n", g, list);
        }
        if (still != null) {
            out.printf(Locale.ROOT, "  (%s is in no group: scaling it changes nothing, %s is placed by its position"
                    + " channels, the clip's translation)%n", still, s.name(unscalable));
        }
    }

    /** Deeper vertices are indented like this depth and labelled with theirs (a 5,000-joint chain: 0.4 MB, not 25 MB). */
    static final int MAX_INDENT = 30;

    static String treeLine(Skeleton s, int v) {
        StringBuilder line = new StringBuilder();
        int depth = s.tree().depth(v);
        line.append("  ".repeat(Math.min(depth, MAX_INDENT) + 1));
        if (depth > MAX_INDENT) {
            line.append("[depth ").append(depth).append("] ");
        }
        line.append(s.isEndSite(v) ? "End Site " : "").append(s.name(v));
        line.append("  ").append(number(s.offset(v, 0))).append(' ').append(number(s.offset(v, 1))).append(' ')
                .append(number(s.offset(v, 2)));
        line.append("  |").append(number(s.boneLength(v))).append('|');
        if (!s.isEndSite(v)) {
            List<String> names = new ArrayList<>();
            StringBuilder order = new StringBuilder();
            for (Channel c : s.channels(v)) {
                names.add(c.bvhName());
                if (c.isRotation()) {
                    order.append("XYZ".charAt(c.axis()));
                }
            }
            line.append("  ").append(names.isEmpty() ? "no channels" : String.join(" ", names));
            if (order.length() > 0) {
                line.append(" (").append(order).append(')');
            }
            if (s.positionsAddedToOffset(v)) {
                line.append(", positions added to the OFFSET");
            }
        }
        return line.toString();
    }

    /** A number with at most 4 decimals, trailing zeros dropped, {@code Locale.ROOT}. */
    static String number(double x) {
        String t = String.format(Locale.ROOT, "%.4f", x);
        if (t.indexOf('.') >= 0) {
            t = t.replaceAll("0+$", "").replaceAll("\\.$", "");
        }
        return t.equals("-0") ? "0" : t;
    }
}

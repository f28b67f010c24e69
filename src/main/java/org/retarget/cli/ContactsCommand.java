package org.retarget.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.retarget.analysis.ContactOptions;
import org.retarget.analysis.ContactSpan;
import org.retarget.analysis.Contacts;
import org.retarget.analysis.PairDistance;
import org.retarget.bvh.BvhFile;
import org.retarget.skeleton.Motion;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget contacts SOURCE.bvh [OTHER.bvh ...]}: the source's contacts and their distances elsewhere. */
@Command(name = "contacts", header = "Lists the contacts of a motion and how well other versions of it keep them.", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false, usageHelpWidth = 100,
        description = {"Lists the contacts of the first motion — pairs of hand, head, knee and foot vertices at least"
            + " 4 bones apart that come closer than the threshold, as spans of frames (gaps of up to 4 frames"
            + " merged) — and, for every other file (a transfer or retargeting of it, same joints), the"
            + " distance of the same pair over the same frames: min and mean, in the file's unit and in %% of"
            + " that file's skeleton height. One row per contact episode (the closest pair of two body parts"
            + " over overlapping frames) unless --all-pairs.", ""},
        footerHeading = "%nExample:%n",
        footer = {"  retarget contacts demo.bvh demo_transfer.bvh demo_dgp.bvh --threshold 0.02"})
public final class ContactsCommand implements Callable<Integer> {

    @Parameters(paramLabel = "IN.bvh", arity = "1..*",
            description = "The source motion, then the motions to compare with it, e.g. demo.bvh demo_dgp.bvh.")
    List<Path> inputs = new ArrayList<>();

    @Option(names = {"--threshold", "--contact-threshold"}, paramLabel = "F", defaultValue = "0.05",
            description = "Contact when closer than F x the source skeleton's height. Default: ${DEFAULT-VALUE}. e.g. --threshold 0.02")
    double threshold;

    @Option(names = "--all-pairs", description = "One row per vertex pair and span instead of per episode.")
    boolean allPairs;

    @Option(names = "--labels", paramLabel = "NAMES", split = ",",
            description = "Column headings, one per IN in order, comma-separated (default: the file names, with their"
                    + " folders where the names repeat). e.g. --labels source,transfer,dgp")
    List<String> labels;

    @Mixin
    PositionChannelsOption positionChannels;

    @Mixin
    VerboseOption verbose;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        Arguments.positive("--threshold", threshold);
        List<String> columns = columnLabels();
        List<Motion> motions = new ArrayList<>();
        for (Path p : inputs) {
            BvhFile file = Inputs.read(p, positionChannels.reading, spec.commandLine().getErr());
            motions.add(file.motion());
        }
        Motion source = motions.get(0);
        for (int i = 1; i < motions.size(); i++) {
            Motion m = motions.get(i);
            if (m.skeleton().vertexCount() != source.skeleton().vertexCount()
                    || !m.skeleton().jointNames().equals(source.skeleton().jointNames())) {
                throw new UserError(ExitCode.USAGE, inputs.get(i) + ": its joints differ from " + inputs.get(0)
                        + "'s; contacts compare motions of the same skeleton topology");
            }
            if (m.frameCount() < source.frameCount()) {
                throw new UserError(ExitCode.USAGE, inputs.get(i) + ": has " + m.frameCount() + " frames, "
                        + inputs.get(0) + " has " + source.frameCount());
            }
        }
        List<ContactSpan> spans = Contacts.detect(source, ContactOptions.defaults().withThresholdFraction(threshold));
        List<ContactSpan> rows = allPairs ? spans : Contacts.episodes(spans, source.skeleton());
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "%s: %d contact %s closer than %s x height (%.4g), %d pair spans%n", inputs.get(0),
                rows.size(), allPairs ? "spans" : "episodes", number(threshold), threshold * source.skeleton().height(),
                spans.size());
        if (rows.isEmpty()) {
            out.printf(Locale.ROOT, "no pair of hand, head, knee or foot vertices (>= 4 bones apart) comes that close;"
                    + " try a larger --threshold, e.g. --threshold %s%n", number(2 * threshold));
            out.flush();
            return ExitCode.OK.code();
        }
        StringBuilder header = new StringBuilder(String.format(Locale.ROOT, "%-40s %11s", "pair", "frames"));
        for (String label : columns) {
            header.append(String.format(Locale.ROOT, "  %-24s", fit(label, 24)));
        }
        out.println(header.toString().stripTrailing());
        StringBuilder units = new StringBuilder(String.format(Locale.ROOT, "%-40s %11s", "", ""));
        for (int i = 0; i < inputs.size(); i++) {
            units.append(String.format(Locale.ROOT, "  %-24s", "min / mean (% height)"));
        }
        out.println(units.toString().stripTrailing());
        List<List<PairDistance>> measured = new ArrayList<>();
        for (Motion m : motions) {
            measured.add(Contacts.measure(rows, m));
        }
        for (int r = 0; r < rows.size(); r++) {
            ContactSpan c = rows.get(r);
            StringBuilder line = new StringBuilder(String.format(Locale.ROOT, "%-40s %11s", fit(c.pairName(), 40),
                    c.firstFrame() + "-" + c.lastFrame()));
            for (int i = 0; i < motions.size(); i++) {
                Motion m = motions.get(i);
                PairDistance d = measured.get(i).get(r);
                line.append(String.format(Locale.ROOT, "  %-24s", String.format(Locale.ROOT, "%.3f / %.3f (%.2f%%)",
                        d.min(), d.mean(), 100 * d.mean() / m.skeleton().height())));
            }
            out.println(line.toString().stripTrailing());
        }
        out.flush();
        return ExitCode.OK.code();
    }

    /**
     * The column headings: {@code --labels}, else each file's name, with its folder's name where two
     * inputs share a name (four {@code 94_01.bvh} from different folders: {@code dgp/94_01.bvh}, …).
     */
    List<String> columnLabels() {
        if (labels != null) {
            if (labels.size() != inputs.size()) {
                throw new UserError(ExitCode.USAGE, "--labels gives " + labels.size() + " names for " + inputs.size()
                        + " files; give one per IN, comma-separated");
            }
            return labels;
        }
        List<String> names = inputs.stream().map(ContactsCommand::fileName).toList();
        List<String> result = new ArrayList<>();
        for (int i = 0; i < inputs.size(); i++) {
            boolean repeated = java.util.Collections.frequency(names, names.get(i)) > 1;
            Path folder = inputs.get(i).toAbsolutePath().getParent();
            result.add(repeated && folder != null && folder.getFileName() != null
                    ? folder.getFileName() + "/" + names.get(i) : names.get(i));
        }
        return result;
    }

    private static String fileName(Path p) {
        return p.getFileName() != null ? p.getFileName().toString() : p.toString();
    }

    private static String fit(String s, int width) {
        return s.length() <= width ? s : s.substring(0, width - 1) + "\u2026";
    }

    private static String number(double d) {
        return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
    }
}

package org.retarget.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.retarget.analysis.ContactOptions;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/**
 * {@code --up-axis}, {@code --labels} and {@code --contact-threshold} of the commands that draw panels
 * ({@code render}, {@code view}), a picocli mixin.
 */
final class PanelOptions {
    @Option(names = {"--up-axis", "--up"}, paramLabel = "AXIS", defaultValue = "y", converter = DrawingAxis.class,
            description = "The up axis: y (CMU and most BVH files, facing +z) or z (facing -y). Default: ${DEFAULT-VALUE}. e.g. --up-axis z")
    int upAxis;

    @Option(names = "--labels", paramLabel = "LABEL", split = ",", splitSynopsisLabel = ",",
            description = "Panel labels, one per input (default: the file names). e.g. --labels original,transfer,retargeted")
    List<String> labels;

    @Option(names = "--contact-threshold", paramLabel = "F", defaultValue = "0.05",
            description = "Contact when closer than F x the skeleton's height. Default: ${DEFAULT-VALUE}. e.g. --contact-threshold 0.1")
    double contactThreshold;

    /** The contact detection these options ask for; a usage error unless the threshold is a number > 0. */
    ContactOptions contacts() {
        Arguments.positive("--contact-threshold", contactThreshold);
        return ContactOptions.defaults().withThresholdFraction(contactThreshold);
    }

    /** The label of input {@code i}: its {@code --labels} entry, else its file name. */
    String label(int i, Path input) {
        if (labels != null) {
            return labels.get(i);
        }
        return input.getFileName() != null ? input.getFileName().toString() : input.toString();
    }

    /** A usage error unless {@code --labels}, when given, names one label per input. */
    void checkLabels(List<Path> inputs) {
        if (labels != null && labels.size() != inputs.size()) {
            throw new UserError(ExitCode.USAGE, "--labels has " + labels.size() + " names for " + inputs.size()
                    + " input files");
        }
    }

    /** The up axes a picture can be drawn with: y or z, as the index 1 or 2. */
    static final class DrawingAxis implements CommandLine.ITypeConverter<Integer> {
        @Override
        public Integer convert(String value) {
            return switch (value.toLowerCase(Locale.ROOT)) {
                case "y" -> 1;
                case "z" -> 2;
                default -> throw new CommandLine.TypeConversionException("expected y or z, was '" + value + "'");
            };
        }
    }
}

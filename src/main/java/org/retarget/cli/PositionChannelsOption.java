package org.retarget.cli;

import org.retarget.bvh.PositionReading;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/** {@code --position-channels auto|replace|add} of the commands that read a motion, a picocli mixin. */
final class PositionChannelsOption {
    @Option(names = "--position-channels", paramLabel = "HOW", defaultValue = "auto", converter = Converter.class,
            description = "Position channels below the root: replace or add to the OFFSET, or auto"
                    + " (default). e.g. --position-channels replace")
    PositionReading reading;

    /** {@code replace}, {@code add} or {@code auto}, case-insensitively. */
    static final class Converter implements CommandLine.ITypeConverter<PositionReading> {
        @Override
        public PositionReading convert(String value) {
            return DgpOptions.parse(PositionReading.class, value, "auto, replace or add");
        }
    }
}

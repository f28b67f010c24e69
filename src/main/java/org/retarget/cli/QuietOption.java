package org.retarget.cli;

import picocli.CommandLine.Option;

/** {@code -q, --quiet} of the commands that report on stderr, a picocli mixin. */
final class QuietOption {
    @Option(names = {"-q", "--quiet"}, description = "Print nothing but errors and warnings about the files.")
    boolean quiet;
}

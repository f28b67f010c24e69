package org.retarget.cli;

import picocli.CommandLine.Option;

/**
 * {@code --verbose} of the subcommands, a picocli mixin. The exception handler of
 * {@link RetargetCommand#commandLine()} looks for it by name and then prints stack traces.
 */
final class VerboseOption {
    @Option(names = "--verbose", description = "Print stack traces of errors.")
    boolean verbose;
}

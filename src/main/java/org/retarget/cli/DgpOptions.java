package org.retarget.cli;

import picocli.CommandLine.Command;

/**
 * The options that only {@code --method dgp} uses (the distance-based method: solver, stop rule,
 * warm start, intermediate skeletons, run report), mixed into {@link RetargetCommand} with
 * {@code @Mixin} so that they can be added here without editing the command. (The bare
 * {@code @Command} lets picocli accept the mixin while it has no options.)
 */
@Command
public final class DgpOptions {
    // Placeholder: the dgp method adds its @Option fields here (none exist until it does).
}

/**
 * The command line: picocli commands that parse arguments, call the pipeline and map failures to
 * {@link org.retarget.cli.ExitCode}s. No computation lives here.
 */
package org.retarget.cli;

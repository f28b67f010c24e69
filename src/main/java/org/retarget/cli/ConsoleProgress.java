package org.retarget.cli;

import me.tongfei.progressbar.ConsoleProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import org.retarget.pipeline.Progress;
import picocli.CommandLine.Model.CommandSpec;

/**
 * Progress bars on standard error. Whether to show them is decided once: standard error is a
 * terminal ({@link RetargetCommand#main} sets {@link RetargetCommand#terminal}; tests never see a
 * bar) and the command is not {@code --quiet}.
 */
final class ConsoleProgress implements Progress {
    private final String unit;
    private final long unitSize;

    private ConsoleProgress(String unit, long unitSize) {
        this.unit = unit;
        this.unitSize = unitSize;
    }

    /** Bars counting steps, for {@code spec}'s command (any subcommand of retarget); or none. */
    static Progress of(CommandSpec spec, boolean quiet) {
        return of(spec, quiet, "", 1);
    }

    /** Bars counting {@code unit}s of {@code unitSize} steps (e.g. " MB", 1e6 bytes); or none. */
    static Progress of(CommandSpec spec, boolean quiet, String unit, long unitSize) {
        Object root = spec.root().userObject();
        boolean terminal = root instanceof RetargetCommand c && c.terminal;
        return terminal && !quiet ? new ConsoleProgress(unit, unitSize) : Progress.NONE;
    }

    @Override
    public Tracker start(String task, long total) {
        ProgressBar bar = new ProgressBarBuilder().setTaskName(task).setInitialMax(total).setUnit(unit, unitSize)
                .setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(200)
                .setConsumer(new ConsoleProgressBarConsumer(System.err)).build();
        return new Tracker() {
            @Override
            public void stepTo(long done) {
                bar.stepTo(done);
            }

            @Override
            public void close() {
                bar.close();
            }
        };
    }
}

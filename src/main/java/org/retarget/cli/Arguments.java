package org.retarget.cli;

/** Checks of option values, failing with {@code --name must be ..., was ...} (exit code USAGE). */
public final class Arguments {
    private Arguments() {
    }

    /** Fails unless {@code value >= min}. */
    public static int atLeast(String option, int value, int min) {
        if (value < min) {
            throw new UserError(ExitCode.USAGE, option + " must be >= " + min + ", was " + value);
        }
        return value;
    }

    /** Fails unless {@code min <= value <= max}. */
    public static int between(String option, int value, int min, int max) {
        if (value < min || value > max) {
            throw new UserError(ExitCode.USAGE, option + " must be between " + min + " and " + max + ", was " + value);
        }
        return value;
    }

    /** Fails unless {@code value > 0} and finite. */
    public static double positive(String option, double value) {
        if (!(value > 0) || Double.isInfinite(value)) {
            throw new UserError(ExitCode.USAGE, option + " must be a number > 0, was " + value);
        }
        return value;
    }
}

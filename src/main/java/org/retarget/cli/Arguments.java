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

    /** Fails unless {@code min <= value <= max} (NaN fails). */
    public static double between(String option, double value, double min, double max) {
        if (!(value >= min && value <= max)) {
            throw new UserError(ExitCode.USAGE, option + " must be a number from " + text(min) + " to " + text(max)
                    + ", was " + text(value));
        }
        return value;
    }

    /** {@code x} as a person writes it: 1e-6, 1e6, 0, 0.25, 1e308. */
    public static String text(double x) {
        if (x == 0 || !Double.isFinite(x)) {
            return x == 0 ? "0" : String.valueOf(x);
        }
        int exponent = (int) Math.round(Math.log10(Math.abs(x)));
        if (Math.abs(exponent) >= 4 && Double.parseDouble("1e" + exponent) == Math.abs(x)) {
            return (x < 0 ? "-" : "") + "1e" + exponent;
        }
        return java.math.BigDecimal.valueOf(x).stripTrailingZeros().toPlainString();
    }

    /** Fails unless {@code value > 0} and finite. */
    public static double positive(String option, double value) {
        if (!(value > 0) || Double.isInfinite(value)) {
            throw new UserError(ExitCode.USAGE, option + " must be a finite number > 0, was " + value);
        }
        return value;
    }
}

package org.retarget.bvh;

import java.util.List;
import org.retarget.skeleton.Motion;

/**
 * What the reader found in one file.
 *
 * @param motion         the skeleton and its frames
 * @param valueDecimals  the most decimal places any motion value needs in plain form (capped at
 *                       {@link BvhWriter#MAX_DECIMALS}); writing with this many keeps every value
 * @param warnings       repairs made while reading, each {@code FILE:LINE: what and what was done}
 * @param plainDecimals  the most decimal places of the values written without an exponent: the
 *                       file's usual precision, which a value such as {@code 1.5e-20} does not raise
 * @param exponentValues the values written with an exponent, with their texts
 * @param addedPositions the values of the position channels read as added to the OFFSET, as written
 */
public record BvhFile(Motion motion, int valueDecimals, List<String> warnings, int plainDecimals,
        ExponentValues exponentValues, AddedPositions addedPositions) {
    public BvhFile {
        warnings = List.copyOf(warnings);
    }

    /** A file without values written with an exponent or position channels read as added. */
    public BvhFile(Motion motion, int valueDecimals, List<String> warnings) {
        this(motion, valueDecimals, warnings, valueDecimals, ExponentValues.NONE, AddedPositions.NONE);
    }
}

package org.retarget.bvh;

import java.util.List;
import org.retarget.skeleton.Motion;

/**
 * What the reader found in one file.
 *
 * @param motion        the skeleton and its frames
 * @param valueDecimals the most decimal places any motion value was written with (capped at
 *                      {@link BvhWriter#MAX_DECIMALS}); writing with this many keeps every value
 * @param warnings      repairs made while reading, each {@code FILE:LINE: what and what was done}
 */
public record BvhFile(Motion motion, int valueDecimals, List<String> warnings) {
    public BvhFile {
        warnings = List.copyOf(warnings);
    }
}

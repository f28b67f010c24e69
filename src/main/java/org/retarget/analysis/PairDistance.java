package org.retarget.analysis;

/**
 * The distance of one vertex pair over a span of frames of some motion.
 *
 * @param min      smallest distance over the span, in the motion's length unit
 * @param mean     mean distance over the frames of the span
 * @param max      largest distance over the span
 * @param minFrame the frame of the smallest distance
 */
public record PairDistance(double min, double mean, double max, int minFrame) {
}

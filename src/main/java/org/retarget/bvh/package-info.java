/**
 * BVH text: tokenizing, parsing and writing. Degrees become radians on reading and degrees again on
 * writing here and nowhere else; every number is read and written with {@link java.util.Locale#ROOT}
 * conventions (a point, never a comma).
 */
package org.retarget.bvh;

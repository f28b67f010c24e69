/**
 * The frame loop and everything around it: angle transfer, distance-based retargeting with warm
 * starts and intermediate skeletons, batches, and run reports. The one stateful place.
 */
package org.retarget.pipeline;

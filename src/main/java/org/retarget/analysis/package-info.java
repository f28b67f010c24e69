/**
 * Measurements of motions: contacts, database statistics of (ζ, ω), naturalness checks, quality
 * figures such as residuals and accelerations.
 */
package org.retarget.analysis;

/**
 * Pure numerics on {@code double[]}: the non-monotone spectral projected gradient method (SPG2 of
 * Birgin, Martínez and Raydan) with its objective and projection interfaces. Imports nothing of
 * this project.
 */
package org.retarget.solve;

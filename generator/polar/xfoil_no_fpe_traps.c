/* Preloaded into Debian's xfoil by propload polar xfoil (LD_PRELOAD). The Debian build asks the
 * gfortran runtime to trap floating-point exceptions (-ffpe-trap), and on CPUs with AVX-512 its
 * viscous solver then dies with SIGFPE on an intermediate that IEEE arithmetic would carry
 * harmlessly. This definition takes the place of the runtime's trap set-up, so the traps stay
 * off; XFOIL's own convergence checks still reject a point that does not converge. */
void _gfortran_set_fpe(int trap_flags);

void _gfortran_set_fpe(int trap_flags) { (void)trap_flags; }

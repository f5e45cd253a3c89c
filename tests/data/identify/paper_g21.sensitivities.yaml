# Seed paper Eq. 64/66: G21^-1 = F_out / X_in = (beta_in / alpha_force) V_Fout / V_in
name: G21_inv
response:  {sensitivity: 7.225e-3, unit: V/N, name: output force gauge (alpha_force)}
reference: {sensitivity: 7559.0, unit: V/m, name: input piston probe (beta_in)}

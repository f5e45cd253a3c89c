# Seed paper Eq. 65/67: G22 = X_in / X_out = (beta_out / beta_in) V_in / V_out
name: G22
response:  {sensitivity: 7559.0, unit: V/m, name: input piston probe (beta_in)}
reference: {sensitivity: 9960.0, unit: V/m, name: output piston probe (beta_out)}

# a DH table saved with the wrong extension
alpha_deg,a_m,d_m,theta_deg
90, 1.41, 0, 0

# One Gaussian of the posterior mixture over the source position s = (x, y) in the head frame
# (the projection onto the ears' horizontal plane, as in Track).
float64 weight               # in [0, 1]; the weights of a Track sum to 1
float64[2] mean              # m, (x, y) in the head frame
float64[4] covariance        # m^2, row-major 2x2 [xx, xy, yx, yy]

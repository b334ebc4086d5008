# Raw values of the seven features of the paper's grasp cost (section 5), before weighting,
# plus the point counts they were computed from. The cost is sum(weight_i * feature_i).
float64 point_cost        # (number of points in the target box)^(1/4), dimensionless
float64 normals           # sum over target-box points of 1 - cos^2(2*theta - pi/2), theta = angle(Gy, normal)
float64 symmetry          # (min quadrant count / max quadrant count) * min(space-box points, 20), Gyz plane
float64 centroid_error    # m, palm front centre to the centroid of the space-box points
float64 collision_count   # points inside the palm or finger boxes, plus the table penalty (see table_penetration)
float64 translation_cost  # m^2, squared distance of the pose to the intended pose
float64 rotation_cost     # (phi / (pi/2))^10, phi the angle between the pose and the intended pose (rad)
uint32 target_points      # points in the target box
uint32 space_points       # points in the space box
uint32 collision_points   # cloud points in the palm or finger boxes (without the table penalty)
float64 table_penetration # m, how far the lowest palm or finger box corner reaches below the table (0 if clear)

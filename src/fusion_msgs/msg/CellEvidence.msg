# What one environment logical sensor's node sends to the environment fusion node: for every
# cell whose value changed since its last message, the lambda message of the sensor's child
# node to the cell's state node (thesis A.14/4.14: lambda(x) = sum_s M(s|x) Lambda(s)), as the
# log ratio ln(lambda(occupied) / lambda(free)). The value REPLACES the sensor's previous one
# for that cell (the sensor node holds the accumulated evidence, its local map), so a lost
# message is healed by the next one that touches the cell. Ch. 5: NodoBay -> FusionBay
# datos_nodo(datos_celda).

Header header            # stamp: measurement time of the newest reading fused; frame_id: the map frame
string sensor            # logical sensor name: one child node per sensor in every cell
float64 resolution       # cell side, m; cell (i, j) covers [i, i+1) x [j, j+1) * resolution in frame_id
bool reset               # true: drop every earlier value of this sensor before applying these
int32[] cell_x           # cell indices, floor(x / resolution) in frame_id
int32[] cell_y
float32[] log_ratio      # ln(lambda(occupied) / lambda(free)); 0 = no information

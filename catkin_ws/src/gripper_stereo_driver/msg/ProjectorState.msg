# State of the gripper's texture projector at the exposure of one stereo frame.
uint8 MODE_OFF = 0
uint8 MODE_ON = 1
uint8 MODE_ALTERNATE = 2        # lit on every other frame
Header header                   # stamp: the exposure time of the frame pair it tags (equal to the images' stamps)
uint8 mode                      # commanded mode
bool lit                        # true if the projector was on during this exposure

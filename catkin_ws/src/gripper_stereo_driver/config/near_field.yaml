# Disparity parameters for the gripper camera's near field (design notes section 5): f = 320 px, B = 0.03 m, so
# depths 0.086-0.60 m are disparities 16-111 px. Names as stereo_image_proc's disparity nodelet.
stereo_algorithm: 0          # block matching (our AVX2 matcher; OpenCV's with fast_block_matching: false)
prefilter_cap: 31
correlation_window_size: 15  # px; the projector's dots are 3-5 px apart at 0.15 m
min_disparity: 16            # px: 0.60 m
disparity_range: 96          # px: up to 111 px = 0.086 m
uniqueness_ratio: 10.0       # %: below stereo_image_proc's 15, +1 % valid pixels on the sim box at the same accuracy
texture_threshold: 10
speckle_size: 100
speckle_range: 4
fast_block_matching: true
threads: 0                   # row bands of the fast matcher in parallel (0: OpenCV's thread count, the cores)

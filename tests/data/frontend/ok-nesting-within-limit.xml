<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: 248 nested goals plus <plan>, <operation> and <surface/>
     make 251 levels, within the nesting limit of 256. -->
<plan name="Deep but fine" format="1">
<goal name="Level 1">
<goal name="Level 2">
<goal name="Level 3">
<goal name="Level 4">
<goal name="Level 5">
<goal name="Level 6">
<goal name="Level 7">
<goal name="Level 8">
<goal name="Level 9">
<goal name="Level 10">
<goal name="Level 11">
<goal name="Level 12">
<goal name="Level 13">
<goal name="Level 14">
<goal name="Level 15">
<goal name="Level 16">
<goal name="Level 17">
<goal name="Level 18">
<goal name="Level 19">
<goal name="Level 20">
<goal name="Level 21">
<goal name="Level 22">
<goal name="Level 23">
<goal name="Level 24">
<goal name="Level 25">
<goal name="Level 26">
<goal name="Level 27">
<goal name="Level 28">
<goal name="Level 29">
<goal name="Level 30">
<goal name="Level 31">
<goal name="Level 32">
<goal name="Level 33">
<goal name="Level 34">
<goal name="Level 35">
<goal name="Level 36">
<goal name="Level 37">
<goal name="Level 38">
<goal name="Level 39">
<goal name="Level 40">
<goal name="Level 41">
<goal name="Level 42">
<goal name="Level 43">
<goal name="Level 44">
<goal name="Level 45">
<goal name="Level 46">
<goal name="Level 47">
<goal name="Level 48">
<goal name="Level 49">
<goal name="Level 50">
<goal name="Level 51">
<goal name="Level 52">
<goal name="Level 53">
<goal name="Level 54">
<goal name="Level 55">
<goal name="Level 56">
<goal name="Level 57">
<goal name="Level 58">
<goal name="Level 59">
<goal name="Level 60">
<goal name="Level 61">
<goal name="Level 62">
<goal name="Level 63">
<goal name="Level 64">
<goal name="Level 65">
<goal name="Level 66">
<goal name="Level 67">
<goal name="Level 68">
<goal name="Level 69">
<goal name="Level 70">
<goal name="Level 71">
<goal name="Level 72">
<goal name="Level 73">
<goal name="Level 74">
<goal name="Level 75">
<goal name="Level 76">
<goal name="Level 77">
<goal name="Level 78">
<goal name="Level 79">
<goal name="Level 80">
<goal name="Level 81">
<goal name="Level 82">
<goal name="Level 83">
<goal name="Level 84">
<goal name="Level 85">
<goal name="Level 86">
<goal name="Level 87">
<goal name="Level 88">
<goal name="Level 89">
<goal name="Level 90">
<goal name="Level 91">
<goal name="Level 92">
<goal name="Level 93">
<goal name="Level 94">
<goal name="Level 95">
<goal name="Level 96">
<goal name="Level 97">
<goal name="Level 98">
<goal name="Level 99">
<goal name="Level 100">
<goal name="Level 101">
<goal name="Level 102">
<goal name="Level 103">
<goal name="Level 104">
<goal name="Level 105">
<goal name="Level 106">
<goal name="Level 107">
<goal name="Level 108">
<goal name="Level 109">
<goal name="Level 110">
<goal name="Level 111">
<goal name="Level 112">
<goal name="Level 113">
<goal name="Level 114">
<goal name="Level 115">
<goal name="Level 116">
<goal name="Level 117">
<goal name="Level 118">
<goal name="Level 119">
<goal name="Level 120">
<goal name="Level 121">
<goal name="Level 122">
<goal name="Level 123">
<goal name="Level 124">
<goal name="Level 125">
<goal name="Level 126">
<goal name="Level 127">
<goal name="Level 128">
<goal name="Level 129">
<goal name="Level 130">
<goal name="Level 131">
<goal name="Level 132">
<goal name="Level 133">
<goal name="Level 134">
<goal name="Level 135">
<goal name="Level 136">
<goal name="Level 137">
<goal name="Level 138">
<goal name="Level 139">
<goal name="Level 140">
<goal name="Level 141">
<goal name="Level 142">
<goal name="Level 143">
<goal name="Level 144">
<goal name="Level 145">
<goal name="Level 146">
<goal name="Level 147">
<goal name="Level 148">
<goal name="Level 149">
<goal name="Level 150">
<goal name="Level 151">
<goal name="Level 152">
<goal name="Level 153">
<goal name="Level 154">
<goal name="Level 155">
<goal name="Level 156">
<goal name="Level 157">
<goal name="Level 158">
<goal name="Level 159">
<goal name="Level 160">
<goal name="Level 161">
<goal name="Level 162">
<goal name="Level 163">
<goal name="Level 164">
<goal name="Level 165">
<goal name="Level 166">
<goal name="Level 167">
<goal name="Level 168">
<goal name="Level 169">
<goal name="Level 170">
<goal name="Level 171">
<goal name="Level 172">
<goal name="Level 173">
<goal name="Level 174">
<goal name="Level 175">
<goal name="Level 176">
<goal name="Level 177">
<goal name="Level 178">
<goal name="Level 179">
<goal name="Level 180">
<goal name="Level 181">
<goal name="Level 182">
<goal name="Level 183">
<goal name="Level 184">
<goal name="Level 185">
<goal name="Level 186">
<goal name="Level 187">
<goal name="Level 188">
<goal name="Level 189">
<goal name="Level 190">
<goal name="Level 191">
<goal name="Level 192">
<goal name="Level 193">
<goal name="Level 194">
<goal name="Level 195">
<goal name="Level 196">
<goal name="Level 197">
<goal name="Level 198">
<goal name="Level 199">
<goal name="Level 200">
<goal name="Level 201">
<goal name="Level 202">
<goal name="Level 203">
<goal name="Level 204">
<goal name="Level 205">
<goal name="Level 206">
<goal name="Level 207">
<goal name="Level 208">
<goal name="Level 209">
<goal name="Level 210">
<goal name="Level 211">
<goal name="Level 212">
<goal name="Level 213">
<goal name="Level 214">
<goal name="Level 215">
<goal name="Level 216">
<goal name="Level 217">
<goal name="Level 218">
<goal name="Level 219">
<goal name="Level 220">
<goal name="Level 221">
<goal name="Level 222">
<goal name="Level 223">
<goal name="Level 224">
<goal name="Level 225">
<goal name="Level 226">
<goal name="Level 227">
<goal name="Level 228">
<goal name="Level 229">
<goal name="Level 230">
<goal name="Level 231">
<goal name="Level 232">
<goal name="Level 233">
<goal name="Level 234">
<goal name="Level 235">
<goal name="Level 236">
<goal name="Level 237">
<goal name="Level 238">
<goal name="Level 239">
<goal name="Level 240">
<goal name="Level 241">
<goal name="Level 242">
<goal name="Level 243">
<goal name="Level 244">
<goal name="Level 245">
<goal name="Level 246">
<goal name="Level 247">
<goal name="Level 248">
<operation><surface/></operation>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</goal>
</plan>
